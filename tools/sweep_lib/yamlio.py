"""YAML reading and writing for tools/sweep.

PyYAML implements YAML 1.1, where `1e-4` (no dot) is a string; yaml-cpp (the
solver's reader) and most people read it as a number. The loader here reads
every YAML 1.2 float form as a float, so a matrix value `8e-5` is a number
in the deck that is written. The dumper keeps key order and writes floats in
a form both readers take as floats (PyYAML writes `8.0e-05`).
"""
import os
import re
import tempfile

try:
    import yaml
except ImportError:  # pragma: no cover - reported by the command line
    yaml = None

from .errors import SweepError

_FLOAT_RE = re.compile(
    r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
    re.X,
)


def require_yaml():
    if yaml is None:
        raise SweepError("PyYAML is missing: apt-get install python3-yaml (or set GRAINSHOCK_PYTHON to a Python that has it)")


if yaml is not None:

    class _Loader(yaml.SafeLoader):
        """SafeLoader with YAML 1.2 floats, refusing duplicate keys."""

    # replace the float resolver
    _Loader.yaml_implicit_resolvers = {
        k: [(tag, rx) for tag, rx in v if tag != "tag:yaml.org,2002:float"]
        for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()
    }
    _Loader.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_RE, list("-+0123456789."))

    def _construct_mapping(loader, node, deep=False):
        loader.flatten_mapping(node)
        out = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=deep)
            if key in out:
                raise yaml.constructor.ConstructorError(
                    None, None, "key '%s' given twice" % key, key_node.start_mark)
            out[key] = loader.construct_object(value_node, deep=deep)
        return out

    _Loader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)

    class _Dumper(yaml.SafeDumper):
        pass

    def _represent_list(dumper, data):
        # short lists of scalars in flow style ([400], [0.0, 1.0]); the rest block style
        flow = len(data) <= 8 and all(not isinstance(x, (dict, list)) for x in data)
        return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)

    _Dumper.add_representer(list, _represent_list)


def load_text(text, source):
    require_yaml()
    try:
        return yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        where = "%s:%d" % (source, mark.line + 1) if mark is not None else source
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise SweepError("%s: not valid YAML: %s" % (where, problem))


def load_file(path, what="file"):
    try:
        with open(path) as fh:
            text = fh.read()
    except FileNotFoundError:
        raise SweepError("%s not found: %s" % (what, path))
    except OSError as exc:
        raise SweepError("cannot read %s %s: %s" % (what, path, exc.strerror or exc))
    return load_text(text, path)


def dump(data):
    require_yaml()
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, default_flow_style=False, width=100)


def flow(value):
    """A value as one line of YAML flow text ([100], 8e-05, minmod)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (int, str)) and not isinstance(value, bool):
        return str(value)
    if value is None:
        return "null"
    require_yaml()
    return yaml.dump(value, Dumper=_Dumper, default_flow_style=True, width=10**6).strip()


def write_atomic(path, text):
    """Write text to path through a temporary in the same folder, fsync, rename."""
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", suffix=".tmp", dir=d)
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # mkstemp makes 0600; a plain file's mode instead
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
