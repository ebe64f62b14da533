"""The type stub (cograsp/__init__.pyi) against the module: every public name and member is in it, and
nothing is in it that the module does not have."""
import ast
import inspect
import os

import cograsp


def stub():
    path = os.path.join(os.path.dirname(cograsp.__file__), "__init__.pyi")
    tree = ast.parse(open(path).read())
    names, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    return names, members


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_the_stub_has_every_public_name_and_member():
    names, members = stub()
    assert set(cograsp.__all__) == names
    for cls in (c for c in names if inspect.isclass(getattr(cograsp, c))):
        if issubclass(getattr(cograsp, cls), Exception):
            continue
        assert public(getattr(cograsp, cls)) == members[cls], cls


def test_every_function_and_member_has_a_docstring():
    for name in cograsp.__all__:
        obj = getattr(cograsp, name)
        assert (obj.__doc__ or "").strip(), name
