"""Python codelets: the slow path for trying an idea before writing it in C++.

    class Doubler(mg.Codelet):
        manifest = mg.Manifest("py.doubler", "twice its input",
                               inputs={"x": "double"}, outputs={"y": "double"},
                               params={"factor": 2.0})
        def proc(self):
            self.write("y", self.params["factor"] * self.read("x"))

    mg.register_codelet(Doubler)   # then `type: py.doubler` in an architecture file
"""
from . import _mindgraph


class Manifest:
    """A codelet type's manifest: its type name, ports and parameters.

    inputs / outputs: {port: type} or {port: (type, doc)} or {port: (type, doc, required)},
    type a memory type name ("double", "int", "bool", "vector", "matrix", "any", ...).
    params: {name: default} or {name: (default, doc)}; the default's Python type gives the
    parameter's type (bool, int, float, str, list of numbers or of strings)."""

    def __init__(self, type_name, doc="", inputs=None, outputs=None, params=None, role="python"):
        self.type_name = type_name
        self.doc = doc
        self.role = role
        self.inputs = _ports(inputs or {})
        self.outputs = _ports(outputs or {})
        self.params = []
        for name, spec in (params or {}).items():
            default, pdoc = spec if isinstance(spec, tuple) else (spec, "")
            self.params.append((name, default, pdoc))


def _ports(spec):
    out = []
    for name, value in spec.items():
        if isinstance(value, str):
            value = (value,)
        type_name = value[0]
        doc = value[1] if len(value) > 1 else ""
        required = value[2] if len(value) > 2 else True
        out.append((name, type_name, bool(required), doc))
    return out


class Codelet(_mindgraph._CodeletBase):
    """Base class of Python codelets. Subclasses set `manifest` (a Manifest) and define
    proc(self); optionally setup(self) (after the ports are bound), on_episode_begin(self)
    and on_episode_end(self). In proc: self.read(port), self.write(port, value),
    self.params (dict), self.cycle, self.name. A subclass defining __init__ must call
    super().__init__() first."""

    manifest = None

    def proc(self):  # pragma: no cover - subclasses define it
        raise NotImplementedError(type(self).__name__ + " defines no proc()")


def register_codelet(cls):
    """Registers a Codelet subclass under its manifest's type name (usable by `type:` in
    architecture files loaded afterwards). Returns the class (usable as a decorator). A type
    name already registered raises ValueError."""
    m = cls.manifest
    if not isinstance(m, Manifest):
        raise TypeError(cls.__name__ + ".manifest must be a mindgraph.Manifest")
    if not (isinstance(cls, type) and issubclass(cls, Codelet)):
        raise TypeError("register_codelet expects a subclass of mindgraph.Codelet")
    _mindgraph._register_codelet(cls, m.type_name, m.doc, m.role, m.inputs, m.outputs, m.params)
    return cls


def codelet_types():
    """Every registered codelet type name (built-in, plugins, Python)."""
    return _mindgraph._codelet_types()
