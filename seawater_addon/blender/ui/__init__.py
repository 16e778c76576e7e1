# SPDX-License-Identifier: GPL-3.0-or-later
"""What the artist touches: properties, panels, operators, registration (the top layer:
it imports batch, sea and look; nothing imports it but the add-on's register())."""
