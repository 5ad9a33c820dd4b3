"""The example boats shipped with the package (the ``configs/`` folder of the repository, installed as
``vpp/examples/*.yaml``), by name."""

from __future__ import annotations

from importlib import resources


def example_names() -> list[str]:
    """Names of the shipped example boats (file stems), sorted."""
    folder = resources.files("vpp") / "examples"
    return sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml"))


def example_text(name: str) -> str:
    """The YAML text of example boat ``name``; KeyError naming the valid names if there is none."""
    names = example_names()
    if name not in names:
        raise KeyError(f"no example boat {name!r}; the examples are {', '.join(names)}")
    return (resources.files("vpp") / "examples" / f"{name}.yaml").read_text(encoding="utf-8")
