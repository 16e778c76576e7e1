# SPDX-License-Identifier: GPL-3.0-or-later
"""What the sea looks like: the material and its derived inputs, images (OpenImageIO), the
test sphere, node creation. The bottom layer: it imports only blender.compat and the core."""
