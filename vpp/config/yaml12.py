"""A YAML reader for users' input files that refuses what it cannot read sanely.

PyYAML's ``safe_load`` implements YAML 1.1, whose implicit typing surprises people: ``010`` is
octal 8, ``yes``/``on``/``no`` are booleans, ``1:30`` is the integer 90, ``1e3`` is a string. It
also keeps the last of two equal keys silently, recurses once per nesting level (a
``RecursionError`` at ~1000 levels) and lets a few aliases stand for an exponentially large
document ("billion laughs"). :class:`Yaml12Loader` fixes each of these:

- scalars are resolved by the YAML 1.2 core schema [1]_ (section 10.3.2): ``true``/``false``
  only, decimal integers (``010`` is ten), ``0o``/``0x`` prefixes, floats with ``.``/``e``,
  ``.inf``/``.nan``, ``null``/``~``; everything else is text (so ``yes`` is the string "yes");
- a key given twice in one mapping is an error naming both lines;
- nesting is limited to :data:`MAX_DEPTH` levels and the document expanded through its aliases
  to :data:`MAX_NODES` nodes;
- an explicit tag must hold a value of its type (``!!bool nonsense`` is an error, not false);
- a ``%YAML 1.1`` (or any version but 1.2) directive is an error: such a file means its scalars
  the 1.1 way, and reading them as 1.2 would change them without a word.

Every refusal is a :class:`yaml.MarkedYAMLError` with a line and column, so the caller reports it
in the same one line as a syntax error.

References
----------
.. [1] Ben-Kiki, O., Evans, C., döt Net, I. (2021). YAML Ain't Markup Language version 1.2,
   revision 1.2.2, section 10.3 "Core Schema". https://yaml.org/spec/1.2.2/
"""

from __future__ import annotations

import math
import re

import yaml
from yaml.events import AliasEvent, DocumentStartEvent
from yaml.nodes import MappingNode, SequenceNode

#: deepest nesting of mappings and lists accepted (a boat file needs 4)
MAX_DEPTH = 32
#: most nodes the document may hold once every alias is expanded (a boat file has ~300)
MAX_NODES = 100_000

_CORE = (  # (tag, pattern, first characters) of the YAML 1.2 core schema, Table 10.3.2
    ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", list("tTfF")),
    ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", list("-+0123456789")),
    ("tag:yaml.org,2002:float",
     r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$",
     list("-+.0123456789")),
)


class YamlLimitError(yaml.MarkedYAMLError):
    """A document this reader refuses (duplicate key, too deep, too large once expanded)."""


class Yaml12Loader(yaml.SafeLoader):
    """``yaml.SafeLoader`` with YAML 1.2 core-schema scalars, unique keys and size limits."""

    yaml_implicit_resolvers: dict = {}

    def __init__(self, stream):
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent, index):
        alias = self.check_event(AliasEvent)
        if not alias:
            self._depth += 1
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise YamlLimitError(None, None, f"nested deeper than {MAX_DEPTH} levels", mark)
        try:
            return super().compose_node(parent, index)
        finally:
            if not alias:
                self._depth -= 1

    def compose_document(self):
        event = self.peek_event()
        if isinstance(event, DocumentStartEvent) and event.version not in (None, (1, 2)):
            version = ".".join(map(str, event.version))
            raise YamlLimitError(None, None, f"the file declares %YAML {version}; this reader reads YAML 1.2 "
                                 "(write %YAML 1.2 or remove the directive)", event.start_mark)
        return super().compose_document()

    def get_single_node(self):
        node = super().get_single_node()
        if node is not None:
            _check_expanded_size(node)
        return node

    def construct_mapping(self, node, deep=False):
        seen: dict = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                first = seen.setdefault(key, key_node.start_mark)
            except TypeError:
                continue  # unhashable key: SafeConstructor reports it
            if first is not key_node.start_mark:
                raise YamlLimitError(None, None, f"key {_short(key)} is given twice (first at line {first.line + 1})",
                                     key_node.start_mark)
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node):
        text = self._typed_scalar(node, "int", "an integer")
        if text.startswith(("0o", "0x")):
            return int(text[2:], 8 if text[1] == "o" else 16)
        return int(text)

    def construct_yaml_float(self, node):
        text = self._typed_scalar(node, "float", "a number").lower()
        if text.endswith(".nan"):
            return math.nan
        if text.endswith(".inf"):
            return -math.inf if text.startswith("-") else math.inf
        return float(text)

    def construct_yaml_bool(self, node):
        return self._typed_scalar(node, "bool", "true or false").lower() == "true"

    def _typed_scalar(self, node, kind: str, meaning: str) -> str:
        """The scalar's text, which must match the core schema's pattern for ``kind`` (an explicit
        ``!!int``/``!!float``/``!!bool`` tag on other text is refused, naming the value)."""
        text = self.construct_scalar(node)
        pattern = _PATTERNS[f"tag:yaml.org,2002:{kind}"]
        if kind == "float" and _PATTERNS["tag:yaml.org,2002:int"].match(text):
            return text  # !!float 3 is 3.0
        if not pattern.match(text):
            raise YamlLimitError(None, None, f"!!{kind} {_short(text)}: must be {meaning}", node.start_mark)
        return text


_PATTERNS = {tag: re.compile(pattern) for tag, pattern, _ in _CORE}
for _tag, _pattern, _first in _CORE:
    Yaml12Loader.add_implicit_resolver(_tag, _PATTERNS[_tag], _first)
Yaml12Loader.add_constructor("tag:yaml.org,2002:int", Yaml12Loader.construct_yaml_int)
Yaml12Loader.add_constructor("tag:yaml.org,2002:float", Yaml12Loader.construct_yaml_float)
Yaml12Loader.add_constructor("tag:yaml.org,2002:bool", Yaml12Loader.construct_yaml_bool)


def _short(value, limit: int = 40) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _check_expanded_size(root) -> None:
    """Refuse a document whose alias-expanded node count exceeds :data:`MAX_NODES`.

    Aliases make the node graph a DAG; the expanded size of a node is one plus the expanded
    sizes of its children, memoised per node, so the check itself is linear in the file.
    """
    sizes: dict[int, int] = {}
    open_: set[int] = set()
    stack = [(root, False)]
    while stack:
        node, children_done = stack.pop()
        if id(node) in sizes:
            continue
        kids = _children(node)
        if not children_done:
            if id(node) in open_:
                raise YamlLimitError(None, None, "an alias (*) refers to a node that contains it", node.start_mark)
            open_.add(id(node))
            stack.append((node, True))
            stack.extend((k, False) for k in kids if id(k) not in sizes)
            continue
        open_.discard(id(node))
        sizes[id(node)] = 1 + sum(sizes[id(k)] for k in kids)
        if sizes[id(node)] > MAX_NODES:
            raise YamlLimitError(None, None, f"the document expands to more than {MAX_NODES:,} values "
                                 "through its aliases (&/*)", node.start_mark)


def _children(node) -> list:
    if isinstance(node, MappingNode):
        return [n for pair in node.value for n in pair]
    if isinstance(node, SequenceNode):
        return list(node.value)
    return []


def load(text: str):
    """Parse one YAML document with :class:`Yaml12Loader` (raises :class:`yaml.YAMLError`)."""
    loader = Yaml12Loader(text)
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()
