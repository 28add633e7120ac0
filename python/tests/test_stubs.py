"""The typed stubs (_manava.pyi) and the compiled module name the same things."""
import ast
import pathlib

import manava
from manava import _manava

STUB = pathlib.Path(manava.__file__).with_name("_manava.pyi")


def stub_names():
    tree = ast.parse(STUB.read_text())
    top, classes = set(), {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            top.add(node.name)
        elif isinstance(node, ast.ClassDef):
            top.add(node.name)
            classes[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            top.add(node.target.id)
    return top, classes


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_every_module_name_is_stubbed_and_exists():
    top, classes = stub_names()
    module = public(dir(_manava)) | {"__version__"}
    stubbed = top - {"FloatArray", "Vec"}
    assert stubbed == module


def test_every_class_member_is_stubbed_and_exists():
    _, classes = stub_names()
    for name, members in classes.items():
        cls = getattr(_manava, name)
        if issubclass(cls, Exception):
            continue
        real = public(dir(cls)) | ({"__copy__", "__deepcopy__"} & set(dir(cls)))
        stubbed = members - {"__init__"}
        assert stubbed == real, name
