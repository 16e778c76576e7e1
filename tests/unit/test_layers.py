"""The Blender glue's layers import only downward: ui -> batch -> sea -> look (-> compat)."""

import ast
from pathlib import Path

import pytest

BLENDER = Path(__file__).resolve().parents[2] / "seawater_addon" / "blender"
LAYERS = ["look", "sea", "batch", "ui"]  # bottom to top


def imported_layers(path, layer):
    """The layers a module imports (relative imports, at any depth of the module)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            found.add(layer)
        elif isinstance(node, ast.ImportFrom) and node.level == 2:
            target = (node.module or "").split(".")[0]
            if target in LAYERS:
                found.add(target)
            elif not target:  # "from .. import compat" or "from .. import sea": by name
                found |= {a.name for a in node.names if a.name in LAYERS}
    return found


@pytest.mark.parametrize("layer", LAYERS)
def test_a_layer_imports_only_itself_and_the_layers_below(layer):
    allowed = set(LAYERS[: LAYERS.index(layer) + 1])
    modules = sorted((BLENDER / layer).glob("*.py"))
    assert modules
    for path in modules:
        above = imported_layers(path, layer) - allowed
        assert not above, f"{path.relative_to(BLENDER)} imports {sorted(above)}, above {layer}"


def test_every_glue_module_lives_in_a_layer():
    loose = sorted(p.name for p in BLENDER.glob("*.py") if p.name not in ("__init__.py", "compat.py"))
    assert loose == []
