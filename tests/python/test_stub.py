"""The type stub (build/abrods/__init__.pyi, made by src/python/make_stub.py) against
the module it describes: every scene key is a keyword of Scene(), every
public member of the module and its classes is declared, and nothing the
module lacks is."""
import ast
import os
import types

import abrods

STUB = os.path.join(os.path.dirname(abrods.__file__), "__init__.pyi")


def parsed():
    with open(STUB) as f:
        return ast.parse(f.read())


def declared(tree):
    """Top-level functions and classes, and each class's members."""
    names, members = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        if isinstance(node, ast.ClassDef):
            members[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    return names, members


def public(obj):
    """Public names, the package's subpackages (abrods.analysis, once imported) aside."""
    return {n for n in dir(obj) if not n.startswith("_") and not isinstance(getattr(obj, n), types.ModuleType)}


def test_the_stub_declares_exactly_the_module():
    names, members = declared(parsed())
    assert names == public(abrods)
    classes = {n for n in names if isinstance(getattr(abrods, n), type)}
    assert classes == {"Scene", "Simulation", "Trap", "Callback"}
    for cls in classes:
        assert public(getattr(abrods, cls)) == members[cls] - {"__init__", "__enter__", "__exit__",
                                                               "__getattr__", "__getitem__"}


def test_every_scene_key_is_a_keyword_of_scene():
    tree = parsed()
    scene = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Scene")
    init = next(n for n in scene.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    keywords = [a.arg for a in init.args.kwonlyargs]
    expected = [k["keyword"] for k in abrods.keys() if k["scope"] == "scene"]
    assert keywords == expected
    assert init.args.kwarg is not None and init.args.kwarg.arg == "keys"  # species keys
    # A choice key is typed by its words, so an editor offers them.
    dynamics = next(a for a in init.args.kwonlyargs if a.arg == "dynamics")
    assert ast.unparse(dynamics.annotation) == "Literal['overdamped', 'inertial']"


def test_the_stubs_keywords_are_accepted():
    # Each choice the stub offers builds a scene (the stub and the parser agree).
    tree = parsed()
    scene = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Scene")
    init = next(n for n in scene.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    for a in init.args.kwonlyargs:
        text = ast.unparse(a.annotation)
        if text.startswith("Literal["):
            for word in ast.literal_eval(text[len("Literal"):]):  # "['a', 'b']", a list
                if a.arg == "placement" and word == "file":
                    continue  # needs a placement file
                abrods.Scene(**{a.arg: word})


def test_every_member_says_what_it_is():
    # An editor shows a member's docstring on hover: none may be empty (a
    # property's setter shares its getter's).
    undocumented = []
    for node in parsed().body:
        body = node.body if isinstance(node, ast.ClassDef) else [node]
        for n in body:
            if not isinstance(n, ast.FunctionDef):
                continue
            if any(ast.unparse(d).endswith(".setter") for d in n.decorator_list):
                continue
            if not ast.get_docstring(n):
                undocumented.append(f"{getattr(node, 'name', '')}.{n.name}")
    assert undocumented == []
