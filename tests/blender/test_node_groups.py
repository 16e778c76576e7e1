"""Node groups built from code: versioned get-or-create, rebuilt in place without breaking users."""

import bpy

from seawater_addon.blender import compat
from seawater_addon.blender.look import shading
from seawater_addon.blender.sea import sea_object
from seawater_addon.core.params import SeaParams
from seawater_addon.node_library import node_groups

G = node_groups.groups


def links_into(node):
    return sorted((l.from_node.name, l.to_socket.identifier) for l in node.id_data.links if l.to_node == node)


def test_rebuilding_an_outdated_group_keeps_sockets_links_and_values(scene):
    mat = shading.sea_material()
    obj = sea_object.create_sea(
        scene.collection, SeaParams(extent="PATCH", resolution=8, waves=2, size=50.0), material=mat
    )
    node = shading.surface_node(mat)
    node.inputs["IOR"].default_value = 1.4
    before_links = links_into(node)
    out_links = sorted((l.to_node.name, l.from_socket.identifier) for l in mat.node_tree.links if l.from_node == node)
    mod = obj.modifiers["SeaWater"]
    size_id = G.socket_identifier(mod.node_group, "Size")
    groups = sorted(g.name for g in bpy.data.node_groups)
    for tree in (node.node_tree, mod.node_group):
        tree[G.VERSION_KEY] = 0
    node_groups.surface.ensure()
    node_groups.sea.ensure()
    assert node.node_tree[G.VERSION_KEY] == node_groups.surface.VERSION
    assert links_into(node) == before_links
    assert (
        sorted((l.to_node.name, l.from_socket.identifier) for l in mat.node_tree.links if l.from_node == node)
        == out_links
    )
    assert abs(node.inputs["IOR"].default_value - 1.4) < 1e-6
    assert G.socket_identifier(mod.node_group, "Size") == size_id and compat.modifier_input(mod, size_id) == 50.0
    assert sorted(g.name for g in bpy.data.node_groups) == groups  # no ".001"
    assert len(sea_object.evaluated_positions(obj)) == 64


def test_a_current_group_is_reused_not_rebuilt():
    tree = node_groups.sea.ensure()
    n = len(tree.nodes)
    marker = tree.nodes.new("NodeReroute")
    assert node_groups.sea.ensure() == tree and len(tree.nodes) == n + 1
    tree.nodes.remove(marker)


def test_sea_group_declares_its_sockets_in_order():
    tree = node_groups.sea.ensure()
    inputs = [i.name for i in tree.interface.items_tree if i.item_type == "SOCKET" and i.in_out == "INPUT"]
    assert inputs == [row[0] for row in node_groups.sea.INPUTS]
