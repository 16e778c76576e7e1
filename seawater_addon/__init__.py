# SPDX-License-Identifier: GPL-3.0-or-later
"""Sea Water: a height-field sea with the light model of Xu, Zhang and Fu (2016).

Only register()/unregister() live here; bpy-bound modules load on register so that the
pure core (seawater_addon.core) and the command line import without Blender's data.
"""


def register():
    from .blender.ui import registration

    registration.register()


def unregister():
    from .blender.ui import registration

    registration.unregister()
