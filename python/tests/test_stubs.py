"""The hand-written stubs describe the native module: same names, same parameters."""

import ast
import inspect
import pathlib

import solarsail
import solarsail._native as native

STUB = pathlib.Path(solarsail.__file__).with_name("_native.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def public(names):
    return {n for n in names if not n.startswith("_") or n == "__version__"}


def test_stub_lists_exactly_the_module_names():
    tree = stub_tree()
    stub_names = set()
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            stub_names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            stub_names.add(node.target.id)
        elif isinstance(node, ast.FunctionDef):
            stub_names.add(node.name)
    stub_names -= {"_ArrayLike", "_F", "_Validity"}
    assert public(stub_names) == public(dir(native))
    # private helpers the package imports are declared too, and exist
    assert {n for n in stub_names - public(stub_names)} <= set(dir(native))


def test_stub_all_is_the_module_all():
    # the stub's __all__ is what type checkers read for `from ._native import *` and for the
    # package's `__all__ += _native.__all__`; at run time pyo3 keeps `_native.__all__`
    (stub_all,) = [
        node.value
        for node in stub_tree().body
        if isinstance(node, ast.Assign) and [t.id for t in node.targets if isinstance(t, ast.Name)] == ["__all__"]
    ]
    names = ast.literal_eval(stub_all)
    assert len(names) == len(set(names))
    assert set(names) == set(native.__all__) == public(dir(native))


def test_stub_methods_match_signatures():
    tree = stub_tree()
    for node in tree.body:
        if not isinstance(node, ast.ClassDef) or not hasattr(getattr(native, node.name), "__mro__"):
            continue
        cls = getattr(native, node.name)
        if issubclass(cls, Exception):
            continue
        stub_members = {f.name: f for f in node.body if isinstance(f, ast.FunctionDef)}
        real = {n for n in dir(cls) if not n.startswith("_")}
        assert set(k for k in stub_members if not k.startswith("_")) == real, node.name
        for name, fn in stub_members.items():
            if name in ("__init__", "__new__"):
                obj = cls
            elif name.startswith("__"):
                continue
            else:
                obj = getattr(cls, name)
            if isinstance(obj, property) or type(obj).__name__ == "getset_descriptor":
                continue
            try:
                sig = inspect.signature(obj)
            except (ValueError, TypeError):
                continue
            real_params = [p for p in sig.parameters if p not in ("self", "cls", "$self", "$cls")]
            stub_params = [a.arg for a in fn.args.posonlyargs + fn.args.args + fn.args.kwonlyargs if a.arg not in ("self", "cls")]
            assert real_params == stub_params, f"{node.name}.{name}: {real_params} vs stub {stub_params}"


def test_package_reexports_and_py_typed():
    assert pathlib.Path(solarsail.__file__).with_name("py.typed").exists()
    for name in solarsail.__all__:
        assert hasattr(solarsail, name)


def test_stub_functions_match_signatures():
    for node in stub_tree().body:
        if not isinstance(node, ast.FunctionDef):
            continue
        sig = inspect.signature(getattr(native, node.name))
        stub_params = [a.arg for a in node.args.args + node.args.kwonlyargs]
        assert list(sig.parameters) == stub_params, node.name
