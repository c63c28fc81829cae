"""Helpers of the bad-input rostests: numbers formatted as the nodes format them, bad values
for a field, setting a field by its path, and a monitor that checks every float of every message
on every topic (genpy introspection: __slots__ and _slot_types) for NaN and Inf."""
import decimal
import math
import threading

import roslib.message
import rospy

NAN, INF = float("nan"), float("inf")


def fmt(v):
    """A number as model::formatNumber writes it: the shortest round-trip digits, fixed or
    scientific, whichever is shorter (fixed on a tie), as C++ std::to_chars does."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    d = decimal.Decimal(repr(v)).normalize()
    fixed = format(d, "f")
    digits, exp = d.as_tuple().digits, d.adjusted()
    mantissa = str(digits[0]) + ("." + "".join(map(str, digits[1:])) if len(digits) > 1 else "")
    sci = ("-" if v < 0 else "") + mantissa + "e" + ("-" if exp < 0 else "+") + "%02d" % abs(exp)
    return fixed if len(fixed) <= len(sci) else sci


def bad_numbers(limit):
    """Values a field limited to [-limit, limit] must refuse: NaN, +-Inf and finite ones beyond."""
    return [NAN, INF, -INF, 1.5 * limit, -1.5 * limit, 1e300]


def range_text(field, value, lo, hi, unit):
    """The problem text of a refused number: "field = value: must be in [lo, hi] [unit]"."""
    return "%s = %s: must be in [%s, %s] [%s]" % (field, fmt(value), fmt(lo), fmt(hi), unit)


def set_field(msg, path, value):
    """Sets msg.a.b.c (or msg.a[1]) to value."""
    *parents, last = path.split(".")
    for p in parents:
        msg = getattr(msg, p)
    if last.endswith("]"):
        name, index = last[:-1].split("[")
        getattr(msg, name)[int(index)] = value
    else:
        setattr(msg, last, value)


_FLOATS = ("float32", "float64")


def non_finite_fields(msg, prefix=""):
    """(path, value) of every NaN or Inf float in msg, recursively."""
    out = []
    for name, kind in zip(msg.__slots__, msg._slot_types):
        value = getattr(msg, name)
        path = prefix + name
        base = kind.split("[")[0]
        if base in _FLOATS:
            values = value if "[" in kind else [value]
            out += [("%s[%d]" % (path, i) if "[" in kind else path, v) for i, v in enumerate(values)
                    if not math.isfinite(v)]
        elif hasattr(value, "__slots__"):
            out += non_finite_fields(value, path + ".")
        elif "[" in kind and value and hasattr(value[0], "__slots__"):
            for i, v in enumerate(value):
                out += non_finite_fields(v, "%s[%d]." % (path, i))
    return out


class FiniteMonitor:
    """Subscribes to every topic the master knows (but those only `own` publishes) and records
    each message with a NaN or Inf in a float field; messages from this process are skipped."""

    def __init__(self):
        self.checked = 0
        self.bad = []  # (topic, publisher, field, value)
        self.topics = []
        self._lock = threading.Lock()
        self._subs = []
        for topic, kind in sorted(rospy.get_published_topics()):
            cls = roslib.message.get_message_class(kind)
            if cls is None:
                raise AssertionError("no Python class for %s (%s): cannot check it" % (kind, topic))
            self.topics.append(topic)
            self._subs.append(rospy.Subscriber(topic, cls, self._callback, callback_args=topic,
                                               queue_size=None))

    def _callback(self, msg, topic):
        caller = msg._connection_header.get("callerid", "")
        if caller == rospy.get_name():
            return
        bad = non_finite_fields(msg)
        with self._lock:
            self.checked += 1
            self.bad += [(topic, caller, f, v) for f, v in bad]

    def close(self):
        for s in self._subs:
            s.unregister()
