"""fapkit's namespace: what `import fapkit` offers is its API (``__all__``), nothing it imports
for itself (numpy, os, typing's names, dataclasses' helpers)."""
import types

import fapkit


def test_every_public_name_is_in___all___and_nothing_else():
    public = {name for name in dir(fapkit) if not name.startswith("_")
              and not isinstance(getattr(fapkit, name), types.ModuleType)}
    assert public == set(fapkit.__all__)
    assert len(fapkit.__all__) == len(set(fapkit.__all__))


def test_no_import_of_fapkit_leaks_into_it():
    for name in ("np", "os", "Optional", "Union", "Tuple", "Sequence", "Iterator", "Any", "dataclass", "field"):
        assert not hasattr(fapkit, name), name


def test_star_import_gives_the_api():
    namespace = {}
    exec("from fapkit import *", namespace)
    assert {"read_fap", "classify", "warp", "Fdt", "ParseError"} <= set(namespace)
    assert "np" not in namespace
