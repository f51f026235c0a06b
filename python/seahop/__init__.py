"""seahop: reachable apex sets, optimal actuator motions and system identification for series-elastic
hopping robots (actuated lossy SLIP), from Python.

One rule for the whole API: every command of the ``seahop`` executable is a function of the same name
(spaces and dashes as underscores: ``seahop hopper-b step`` is ``seahop.hopper_b_step``), its keyword
arguments are the command's options (dashes as underscores, same defaults and units), and it returns the
dict that the command writes as JSON. The function runs the very same command in-process, so defaults,
checks and messages are those of the command line::

    import seahop
    r = seahop.apex(preset="initial", apex=(1.0, 0.7), alpha_td="neutral", motion="accel", t0=0.05, amp=0.08)
    r["apex_out"]["xdot"]

Values: numbers and strings as on the command line; a tuple or list is a comma-separated list (``apex=(1.0,
0.7)``); a flag is ``True`` (``False`` leaves it out; any other value is a TypeError); an on/off option also
takes ``True``/``False``; parameter overrides are ``set={"k": 1800, "precompression": 0.03}``; ``config=`` is
a YAML path or a dict of parameter keys. Files are written only when ``out=`` (or another output path such as
``trajectory=``) is given, all together once the command has succeeded. Lists of numbers in the result
(points, vertices, trajectories) are numpy arrays (JSON null -> NaN), a list of records (the sampled points) a
dict of column arrays: see ``from_json``. Bad input raises ValueError with the message the command line
prints, the options named as keywords (``grid=``, not ``--grid``); ``threads=0`` is every core in every
function that takes ``threads``; an output that cannot be written raises OSError; numerical failures are statuses in the result. The
calls release the GIL, so Python threads run commands concurrently. Progress is off by default; ``progress=f``
(for the commands with a ``--progress`` option) calls ``f(done, total, stage)`` as the command goes, on the
calling thread (``total`` is None while a stage's total is not known, e.g. a fit's iterations); ``progress="on"`` draws the command line's progress line on stderr. An exception raised by
``f`` is raised once the command has returned.

``seahop.apex_batch(t0=..., amp=..., threads=0, ...)`` is the vectorised apex step over arrays.
``seahop.from_json(obj)`` applies the array conversion to JSON that the command line wrote.
"""

import json as _json
import numbers as _numbers
import os as _os
import re as _re
import tempfile as _tempfile

import numpy as _np

from . import _seahop

__all__ = ["apex_batch", "from_json", "commands"]

# Options whose value is a file the command writes: giving one writes files.
_OUTPUT_OPTIONS = {"out", "trajectory"}


def _number(v):
    if isinstance(v, bool):
        return "on" if v else "off"
    if isinstance(v, _numbers.Integral):
        return str(int(v))
    if isinstance(v, _numbers.Real):
        return float.__repr__(float(v))  # shortest text that reads back as the same double
    return str(v)


def _text(v):
    if isinstance(v, (str, _os.PathLike)):
        return _os.fspath(v)
    if isinstance(v, (tuple, list, _np.ndarray)):
        return ",".join(_number(x) for x in _np.asarray(v).ravel().tolist())
    return _number(v)


def _overrides(d):
    """set={"k": 1800} -> ["k=1800"] (each a --set KEY=VALUE)."""
    return ["%s=%s" % (k, _number(v)) for k, v in d.items()]


def _config_file(d):
    """config={...}: the parameter keys written as the YAML file the command reads (JSON is YAML), in a
    temporary folder the caller cleans up; returns (folder, path)."""
    temp = _tempfile.TemporaryDirectory(prefix="seahop-config-")
    path = _os.path.join(temp.name, "config.yaml")
    with open(path, "w") as f:
        _json.dump(d, f)
    return temp, path


def _keyword_message(message, options):
    """The command line's message with each of these options named as the keyword that sets it: `--grid`
    is `grid=`, `--t0[2]` is `t0[2]` (an element of an array), `--set k=1e308` is `set={"k": 1e308}`."""
    def keyword(m):
        key = m.group(1).replace("-", "_").lower()
        if key not in options:
            return m.group(0)
        if m.group(2):  # an element: what follows it stays as it was
            return key + m.group(0)[2 + len(m.group(1)):]
        if key == "set" and m.group(3):
            k, _, v = m.group(3).partition("=")
            return 'set={"%s": %s}' % (k, v)
        return key + "="
    # "--amp 0.5", "--alpha-td = 200" and "--threads: '-1'" read "amp=0.5", "alpha_td=200", "threads='-1'"
    return _re.sub(r"--([A-Za-z][\w-]*)(\[\d+\])?(?: (\w+=[^:\s]+)| = | |: (?='))?", keyword, message)


def _run(options, call, *args):
    """call(*args), its ValueError or OSError worded for Python (_keyword_message)."""
    try:
        return call(*args)
    except (ValueError, OSError) as e:
        raise type(e)(_keyword_message(str(e), options)) from None


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _is_scalar(x):
    return x is None or isinstance(x, (int, float, str, bool))


def _column(values):
    if all(isinstance(x, bool) for x in values):
        return _np.array(values, dtype=bool)
    if all(isinstance(x, str) for x in values):
        return _np.array(values, dtype=str)
    converted = from_json(list(values))
    return converted if isinstance(converted, _np.ndarray) else list(values)


def from_json(obj):
    """A parsed JSON result with its lists of numbers as numpy arrays: a list of numbers (null -> NaN) is a
    1-D array, a list of equal-length number lists (vertices, trajectories) a 2-D array, and a list of
    records with the same keys (a table, such as the sampled points of `reach`) a dict of columns, each an
    array."""
    if isinstance(obj, dict):
        return {k: from_json(v) for k, v in obj.items()}
    if isinstance(obj, list) and obj and all(isinstance(x, dict) for x in obj):
        keys = list(obj[0])
        if all(list(x) == keys and all(_is_scalar(v) for v in x.values()) for x in obj):
            return {k: _column([x[k] for x in obj]) for k in keys}
    if isinstance(obj, list) and obj:
        if all(_is_number(x) or x is None for x in obj) and any(_is_number(x) for x in obj):
            if all(isinstance(x, int) for x in obj):
                return _np.array(obj, dtype=_np.int64)
            return _np.array([_np.nan if x is None else x for x in obj], dtype=float)
        items = [from_json(x) for x in obj]
        if all(isinstance(a, _np.ndarray) for a in items) and len({a.shape for a in items}) == 1:
            return _np.stack(items)
        return items
    return obj


class _Command:
    def __init__(self, spec):
        self.path = spec["path"]
        self.name = "_".join(self.path).replace("-", "_")
        self.options = {}
        self.positionals = []
        for o in spec["options"]:
            key = o["name"].replace("-", "_").lower()
            self.options[key] = o
            if o["positional"]:
                self.positionals.append(key)
        self.has_json = "json" in self.options
        self.__doc__ = self._doc(spec)

    def _doc(self, spec):
        lines = ["seahop " + " ".join(self.path) + ": " + spec["help"], "", "Keyword arguments:"]
        for key, o in self.options.items():
            if key == "json":
                continue
            default = " (flag)" if o["flag"] else (" [default: %s]" % o["default"] if o["default"] else "")
            if key in _OUTPUT_OPTIONS:  # the command line's default folder is not Python's
                default = " [default: None: nothing is written]"
            elif key == "progress":
                default = " [default: off; a callable f(done, total, stage), or \"on\"]"
            elif key == "threads":
                default = " [default: 0, every core]"
            req = " (required)" if o["required"] else ""
            lines.append("  %s%s%s: %s" % (key, req, default, o["help"]))
        lines += ["", "Returns the dict the command writes as JSON (lists of numbers as numpy arrays)."]
        return "\n".join(lines)

    def args(self, positional, kwargs):
        """The command line for these arguments and whether files are to be written."""
        if len(positional) > len(self.positionals):
            raise TypeError("%s() takes %d positional arguments" % (self.name, len(self.positionals)))
        given = dict(zip(self.positionals, positional))
        for k, v in kwargs.items():
            if k in given:
                raise TypeError("%s() got multiple values for argument '%s'" % (self.name, k))
            given[k] = v
        args = list(self.path)
        write_files = False
        temp = None
        callback = None
        # Progress is off unless asked for: progress=f calls f(done, total, stage); "on" draws the
        # command line's progress line on stderr.
        if "progress" in self.options and given.get("progress") is None:
            given["progress"] = "off"
        for key, v in given.items():
            o = self.options.get(key)
            if o is None or key == "json":
                raise TypeError("%s() got an unexpected keyword argument '%s'" % (self.name, key))
            if v is None:
                continue
            if key == "progress" and callable(v):
                callback, v = v, "on"
            flag = "--" + o["name"]
            if o["positional"]:
                args.append(_text(v))
            elif o["flag"]:  # a bare flag: True gives it, False leaves it out
                if not isinstance(v, (bool, _np.bool_)):
                    raise TypeError("%s() argument '%s' is a flag: expected True or False, got %r"
                                    % (self.name, key, v))
                if v:
                    args.append(flag)
            elif key == "set" and isinstance(v, dict):
                for item in _overrides(v):
                    args += [flag, item]
            elif key == "config" and isinstance(v, dict):
                temp, path = _config_file(v)
                args += [flag, path]
            elif o["repeatable"] and isinstance(v, (list, tuple)) and not all(_is_number(x) for x in v):
                for item in v:
                    args += [flag, _text(item)]
            else:
                args += [flag, _text(v)]
            if key in _OUTPUT_OPTIONS:
                write_files = True
        missing = [k for k in self.positionals if k not in given]
        if missing:
            raise TypeError("%s() missing required argument '%s'" % (self.name, missing[0]))
        # A required output folder that was not given: the command runs, nothing is written.
        if "out" in self.options and self.options["out"]["required"] and "out" not in given:
            args += ["--out", "."]
        if self.has_json:
            args.append("--json")
        return args, write_files, temp, callback

    def __call__(self, *positional, **kwargs):
        args, write_files, temp, callback = self.args(positional, kwargs)
        try:
            result = _run(self.options, _seahop.run, args, write_files, callback)
        finally:
            if temp is not None:
                temp.cleanup()
        return from_json(_json.loads(result))


def _make_function(cmd):
    def f(*args, **kwargs):
        return cmd(*args, **kwargs)

    f.__name__ = f.__qualname__ = cmd.name
    f.__doc__ = cmd.__doc__
    f.command = cmd
    return f


_COMMANDS = {}
for _spec in _json.loads(_seahop.commands()):
    _cmd = _Command(_spec)
    _COMMANDS[_cmd.name] = _cmd
    globals()[_cmd.name] = _make_function(_cmd)
    __all__.append(_cmd.name)


def commands():
    """The names of the command functions, each documented like `seahop COMMAND --help`."""
    return sorted(_COMMANDS)


def apex_batch(t0, amp, threads=0, progress=None, **kwargs):
    """The apex step of ``seahop.apex`` over arrays: ``t0`` [s] and ``amp`` [m] broadcast against each other;
    the other keyword arguments are those of ``seahop.apex`` (preset, config, set, apex, alpha_td, motion,
    rtol), with its defaults. ``threads=0`` (the default) uses every core, as in every function. Returns a
    dict of arrays of the broadcast shape: ``x``, ``xdot``, ``y`` (next apex; NaN where the status is not ok:
    there is no next apex), ``min_spring_length`` and ``status`` (strings, as ``apex()["status"]``, element by
    element with the values: ``status[i] == "ok"`` exactly where ``xdot[i]`` is a number), and
    ``alpha_td_deg``. Equals a loop of ``seahop.apex`` exactly.
    Progress is off by default; ``progress=f`` calls ``f(done, total, "apex_batch")`` about every 0.2 s and at
    the end (an exception raised by ``f`` stops the batch and propagates)."""
    cmd = _COMMANDS["apex"]
    allowed = {"preset", "config", "set", "apex", "alpha_td", "motion", "rtol"}
    for k in kwargs:
        if k not in allowed:
            raise TypeError("apex_batch() got an unexpected keyword argument '%s'" % k)
    t0, amp = _np.broadcast_arrays(_np.asarray(t0, dtype=float), _np.asarray(amp, dtype=float))
    shape = t0.shape

    def option(key):
        v = kwargs.get(key)
        return cmd.options[key]["default"] if v is None else _text(v)

    overrides = kwargs.get("set") or []
    if isinstance(overrides, dict):
        overrides = _overrides(overrides)
    config = kwargs.get("config") or ""
    temp = None
    if isinstance(config, dict):
        temp, config = _config_file(config)
    try:
        r = _run(allowed | {"t0", "amp", "threads"}, _seahop.apex_batch, option("preset"), _os.fspath(config), list(overrides),
                 option("apex"), option("alpha_td"), option("motion"), float(option("rtol")),
                 _np.ascontiguousarray(t0).ravel(), _np.ascontiguousarray(amp).ravel(), int(threads), progress)
    finally:
        if temp is not None:
            temp.cleanup()
    out = {k: _np.asarray(r[k]).reshape(shape) for k in ("x", "xdot", "y", "min_spring_length")}
    out["status"] = _np.array(r["status"], dtype=str).reshape(shape)
    out["alpha_td_deg"] = r["alpha_td_deg"]
    return out
