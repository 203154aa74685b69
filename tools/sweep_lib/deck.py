"""Deck paths (`granular.bins[1].diameter`), setting them in a YAML tree, and
checking them against the solver's key schema (`grainshock --keys`)."""
import copy
import difflib
import errno
import re
import subprocess
import time

_NAME = r"[A-Za-z_][A-Za-z0-9_]*"
_SEGMENT_RE = re.compile(r"^(%s)((?:\[\d+\])*)$" % _NAME)


class PathError(Exception):
    """A deck path that is malformed or cannot be set in this deck."""


def parse_path(path):
    """'a.b[1].c' -> [('key','a'), ('key','b'), ('index',1), ('key','c')]."""
    if not isinstance(path, str) or not path:
        raise PathError("a deck path must be a non-empty string like section.key or section.list[0].key")
    tokens = []
    for seg in path.split("."):
        m = _SEGMENT_RE.match(seg)
        if not m:
            raise PathError("'%s' is not a deck path (expected names joined by '.', list indices as [N])" % path)
        tokens.append(("key", m.group(1)))
        for idx in re.findall(r"\[(\d+)\]", m.group(2)):
            tokens.append(("index", int(idx)))
    return tokens


def _prefix(tokens, n):
    out = ""
    for kind, v in tokens[:n]:
        out += ("[%d]" % v) if kind == "index" else (("." if out else "") + v)
    return out


def set_path(deck, path, value):
    """Set `path` in the YAML tree `deck` (a dict) to `value`, in place.

    Missing sections on the way are created; list indices must exist in the
    deck (an index past the end is an error, as is indexing a non-list or
    naming a key inside a non-section)."""
    tokens = parse_path(path)
    node = deck
    for n, (kind, v) in enumerate(tokens):
        last = n == len(tokens) - 1
        where = _prefix(tokens, n) or "the deck"
        if kind == "key":
            if not isinstance(node, dict):
                raise PathError("%s is a %s, not a section, so it has no key '%s'" % (where, _kind(node), v))
            if last:
                node[v] = copy.deepcopy(value)
                return
            if v not in node or node[v] is None:
                if tokens[n + 1][0] == "index":
                    raise PathError("%s has no list '%s' to index" % (where, v))
                node[v] = {}
            node = node[v]
        else:
            if not isinstance(node, list):
                raise PathError("%s is a %s, not a list, so it has no index [%d]" % (where, _kind(node), v))
            if v >= len(node):
                raise PathError("index [%d] is out of range: %s has %d entr%s" % (
                    v, where, len(node), "y" if len(node) == 1 else "ies"))
            if last:
                node[v] = copy.deepcopy(value)
                return
            node = node[v]


def get_path(deck, path):
    """The value at `path`, or raise KeyError."""
    node = deck
    for kind, v in parse_path(path):
        if kind == "key":
            if not isinstance(node, dict) or v not in node:
                raise KeyError(path)
        else:
            if not isinstance(node, list) or v >= len(node):
                raise KeyError(path)
        node = node[v]
    return node


def _kind(node):
    if isinstance(node, dict):
        return "section"
    if isinstance(node, list):
        return "list"
    if node is None:
        return "null value"
    return "%s value" % type(node).__name__


# ---- the solver's schema -----------------------------------------------------

_KEYS_ROW_RE = re.compile(r"^\|\s*`([^`]+)`\s*\|\s*([^|]*?)\s*\|")


def exec_retry(argv, timeout, **kw):
    """subprocess.run, retried for up to a minute while the binary is being
    rebuilt (ETXTBSY 'text file busy', or EACCES while the linker writes it)."""
    deadline = time.monotonic() + 60.0
    while True:
        try:
            return subprocess.run(argv, timeout=timeout, **kw)
        except OSError as exc:
            if exc.errno in (errno.ETXTBSY, errno.EACCES) and time.monotonic() < deadline:
                time.sleep(2.0)
                continue
            raise


def load_schema(binary):
    """{normalised key: type} from `binary --keys`; None where it cannot be had."""
    try:
        res = exec_retry([binary, "--keys"], timeout=60, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, universal_newlines=True)
    except (OSError, subprocess.SubprocessError):
        return None
    if res.returncode != 0:
        return None
    schema = {}
    for line in res.stdout.splitlines():
        m = _KEYS_ROW_RE.match(line)
        if m and m.group(1) != "key":
            schema[m.group(1)] = m.group(2)
    return schema or None


def normalise(path):
    return re.sub(r"\[\d+\]", "[]", path)


def check_schema(path, schema):
    """Raise PathError if the solver does not know `path`."""
    if schema is None:
        return
    norm = normalise(path)
    if norm in schema:
        return
    # an element of a list-valued key: mesh.cells[0]
    base = norm
    while base.endswith("[]"):
        base = base[:-2]
        if base in schema and schema[base].startswith("list of"):
            return
    close = difflib.get_close_matches(norm, list(schema), n=1, cutoff=0.6)
    hint = " (closest known key: %s)" % close[0] if close else ""
    raise PathError("unknown deck key '%s'%s" % (path, hint))
