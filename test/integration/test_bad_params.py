#!/usr/bin/env python3
"""rostest: every parameter of every node, of the wrong type or out of range, and every kind of
bad vessel file (missing, empty, malformed YAML, not a mapping, wrong node types, a bad value),
make the node exit with status 2 at start-up, with a [FATAL] line naming the parameter, its
value and what is allowed.

The parameters are found, not listed: each node is started once with its defaults and logs every
parameter it resolved ("name = value [unit]"); the value's form gives its type. Each node is then
started a few times with every parameter bad at once (a node reports every problem in one pass),
the k-th start giving each parameter the k-th bad value of its type. The binaries are run
directly (not through rosrun), several at a time."""
import os
import re
import signal
import subprocess
import tempfile
import time
import unittest
from concurrent.futures import ThreadPoolExecutor

import rosgraph
import roslib.packages
import rospkg
import rospy
import rostest
import yaml

import bad_input_utils as b

NODES = ["dynamics_node", "actuator_node", "environment_node", "sensor_node", "autopilot_node"]
ENUMERATED = {"integrator", "attitude", "model", "waves/spectrum"}  # texts with a list of values
RESOLVED = re.compile(r"^\[ INFO\] \[[^\]]*\]: (/\S+): (\S+) = (.*)$")
ENV = dict(os.environ, ROSCONSOLE_STDOUT_LINE_BUFFERED="1")
COLOUR = re.compile(r"\x1b\[[0-9;]*m")


def exe(node):
    return roslib.packages.find_node("catamaran_sim", node)[0]


def kind_of(name, value):
    """The type of a parameter from the form of its resolved value."""
    if name == "vessel":
        return "vessel"
    if name == "frame_prefix":
        return "prefix"
    if name.endswith("frame"):
        return "frame"
    if name in ENUMERATED:
        return "enumerated"
    if value.startswith("'"):
        raise AssertionError("%s = %s: a text parameter this test does not know how to break" % (name, value))
    if value.startswith("["):
        if not re.match(r"^\[.*\] \[.*\]$", value):
            return "texts"
        size = len(value[1:value.index("]")].split(",")) if value[1] != "]" else 0
        return "numbers%d" % size
    if value in ("true", "false"):
        return "boolean"
    if re.match(r"^\S+ \[.*\]$", value):
        return "number"
    if re.match(r"^-?\d+$", value):
        return "integer"
    raise AssertionError("%s = %s: unknown form" % (name, value))


def bad_values(kind, files):
    """(value, key suffix, the value as the node shows it, what the line says) for each bad value
    of a kind. A string is given on the command line (_name:=value); a list or a number is set on
    the parameter server. A suffix None: the line need not name the key (a vessel file's line)."""
    nums = [(b.NAN, "nan"), (b.INF, "inf"), (-b.INF, "-inf"), (1e300, "1e+300"), (-1e300, "-1e+300")]
    if kind == "number":
        return [(repr(v), "", s, "must be") for v, s in nums] + [("abc", "", "abc", "must be a number"),
                                                                ("true", "", "true", "must be a number")]
    if kind == "integer":
        return [("-5", "", "-5", "must be"), ("2.5", "", "2.5", "must be a whole number"),
                ("abc", "", "abc", "must be a whole number"), ("true", "", "true", "must be a whole number"),
                ("1e300", "", "1e+300", "must be a whole number")]
    if kind == "boolean":
        return [(v, "", v, "must be true or false") for v in ("maybe", "1", "0.5")]
    if kind == "enumerated":
        return [("bogus", "", "bogus", "must be one of"), ("5", "", "5", "must be a string")]
    if kind == "frame":  # frame_prefix is "a b" only where the frames are 5 (not strings)
        return [("", "", "''", "must be non-empty, without spaces"),
                ("a b", "", "'a b'", "must be non-empty, without spaces"), ("5", "", "5", "must be a string")]
    if kind == "prefix":
        return [("5", "", "5", "must be a string")] * 2 + [("a b", "", "'a b'", "must be without spaces")]
    if kind == "vessel":
        return files
    if kind == "texts":
        return [(["bogus"], "", "bogus", "each entry must be one of"), (5, "", "5", "must be a list of strings"),
                ([5], "[0]", "5", "must be a string")]
    size = int(kind[len("numbers"):])
    n = max(size, 2)
    out = [([v] + [0.0] * (n - 1), "[0]", s, "must be") for v, s in nums + [("abc", "abc")]]
    # Not a list; the wrong length (for a list of pairs, an odd one).
    return out + [(5, "", "5", "must be a list of"), ([0.0] * (n - 1 if size else 3), "", "(a list of %d)" % (n - 1 if size else 3), "must be a list of")]


def vessel_files(folder):
    """Bad vessel files, as bad_values gives them."""
    src = os.path.join(rospkg.RosPack().get_path("catamaran_sim"), "config", "catamaran.yaml")
    good = yaml.safe_load(open(src))

    def write(name, text):
        path = os.path.join(folder, name)
        open(path, "w").write(text)
        return path

    wrong_types = dict(good, rigid_body=5, constants=dict(good["constants"], g=[1, 2]))
    negative = dict(good, rigid_body=dict(good["rigid_body"], mass=-55.0))
    return [
        ("/nonexistent/boat.yaml", None, "(file) = /nonexistent/boat.yaml", "cannot be opened"),
        (write("empty.yaml", ""), None, "empty.yaml", "must be a YAML mapping of keys"),
        (write("syntax.yaml", "name: x\nconstants: {g: 9.81\n"), None, "syntax.yaml", "is not valid YAML"),
        (write("list.yaml", "- 1\n- 2\n"), None, "list.yaml", "must be a YAML mapping of keys"),
        (write("types.yaml", yaml.safe_dump(wrong_types)), None, "rigid_body = 5", "must be a mapping"),
        (write("types2.yaml", yaml.safe_dump(wrong_types)), None, "constants.g = (a list)", "must be a number"),
        (write("negative.yaml", yaml.safe_dump(negative)), None, "rigid_body.mass = -55", "must be in (0, 1e+07] [kg]"),
        ("5", "", "5", "must be a string"),
    ]


def start(node, name, args=()):
    return subprocess.Popen([exe(node), "__name:=" + name] + list(args), stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=ENV)


def output(p, timeout):
    """The process's output without colour codes, once it has exited."""
    return COLOUR.sub("", p.communicate(timeout=timeout)[0])


def discover(node):
    """{parameter: its resolved value} of a node started with its defaults."""
    name = "probe_" + node
    p = start(node, name)
    master = rosgraph.Master("/test_bad_params")
    deadline = time.time() + 30
    try:
        while time.time() < deadline and p.poll() is None:
            pubs = master.getSystemState()[0]
            if any("/" + name in nodes for topic, nodes in pubs if topic != "/rosout"):
                break
            time.sleep(0.05)
        ok = p.poll() is None
    finally:
        p.send_signal(signal.SIGINT)
        out = output(p, 20)
    assert ok, "%s did not start with its defaults:\n%s" % (node, out)
    params = {}
    for line in out.splitlines():
        m = RESOLVED.match(line)
        if m and m.group(1) == "/" + name:
            params[m.group(2)] = m.group(3)
    assert params, "%s logged no parameters:\n%s" % (node, out)
    return params


class BadParams(unittest.TestCase):
    def run_bad(self, node, name, scalars, lists):
        """Starts a node with bad parameters; its exit status and output."""
        for k, v in lists.items():
            rospy.set_param("/%s/%s" % (name, k), v)
        p = start(node, name, ["_%s:=%s" % kv for kv in scalars.items()])
        try:
            out = output(p, 30)
        except subprocess.TimeoutExpired:
            p.kill()
            out = output(p, 30)
            raise AssertionError("%s did not exit within 30 s:\n%s" % (name, out))
        return p.returncode, out

    @staticmethod
    def missing_lines(name, status, out, expected):
        """What is wrong with a refused start: its status if not 2, each expected line not there."""
        if status != 2:
            return ["%s exited %s:\n%s" % (name, status, out)]
        fatal = [line for line in out.splitlines() if "[FATAL]" in line]
        wrong = []
        for key, shown, says in expected:
            want = shown if key is None else "%s = %s" % (key, shown)
            if not any(want in line and says in line for line in fatal):
                wrong.append("%s: no [FATAL] line with '%s' and '%s'" % (name, want, says))
        return wrong

    def test_every_parameter_of_every_node(self):
        folder = tempfile.mkdtemp()
        files = vessel_files(folder)
        with ThreadPoolExecutor(max_workers=3) as pool:
            found = dict(zip(NODES, pool.map(discover, NODES)))
        runs = []  # (node, name, scalars, lists, expected lines)
        for node, params in found.items():
            kinds = {p: kind_of(p, v) for p, v in params.items()}
            count = max(len(bad_values(k, files)) for k in kinds.values())
            for i in range(count):
                name = "bad_%s_%d" % (node, i)
                scalars, lists, expected = {}, {}, []
                for p, k in kinds.items():
                    values = bad_values(k, files)
                    value, suffix, shown, says = values[i % len(values)]
                    (scalars if isinstance(value, str) else lists)[p] = value
                    expected.append((None if suffix is None else "/%s/%s%s" % (name, p, suffix), shown, says))
                runs.append((node, name, scalars, lists, expected))
        # environment_node: a group that is not a mapping, an unknown key.
        runs.append(("environment_node", "bad_env_groups", {"wind": "5", "current": "abc", "waves/sped": "1"}, {},
                     [("/bad_env_groups/wind", "(not a mapping)", "must be a mapping of wind keys"),
                      ("/bad_env_groups/current", "(not a mapping)", "must be a mapping of current keys"),
                      ("/bad_env_groups/waves/sped", "(set)", "unknown key")]))
        t0 = time.time()
        with ThreadPoolExecutor(max_workers=3) as pool:
            results = list(pool.map(lambda r: self.run_bad(*r[:4]), runs))
        wrong = []
        for (node, name, _, _, expected), (status, out) in zip(runs, results):
            wrong += self.missing_lines(name, status, out, expected)
        self.assertEqual(wrong, [], "\n".join(wrong))
        cases = sum(len(r[4]) for r in runs)
        for node, params in found.items():
            print("[ measured ] %s: %d parameters, %d starts" % (node, len(params),
                                                                 sum(1 for r in runs if r[0] == node)))
        print("[ measured ] %d starts with bad parameters in %.1f s, each exiting 2 naming every one" %
              (len(runs), time.time() - t0))
        print("bad-input cases tried: %d" % cases)

    def test_bag_recorder_parameters(self):
        """The recorder (record:=true): each parameter missing, empty, of the wrong type or out
        of range exits 2 naming it; a bag that cannot be written exits 1."""
        runs = [
            ("bad_rec_0", {}, [("bag", "(not set)", "is required"), ("topics", "(not set)", "is required")]),
            ("bad_rec_1", {"bag": "", "topics": [], "queue_size": 0, "chunk_size_kb": 0, "split_size_mb": -1},
             [("bag", "''", "must be a file path"), ("topics", "[]", "must be a non-empty list"),
              ("queue_size", "0", "must be in [1, 1e+08]"), ("chunk_size_kb", "0", "must be in [1, 1048576]"),
              ("split_size_mb", "-1", "must be in [0, 1048576]")]),
            ("bad_rec_2", {"bag": 5, "topics": 5, "queue_size": 2.5, "chunk_size_kb": 1048577, "split_size_mb": "abc"},
             [("bag", "5", "must be a string"), ("topics", "5", "must be a list of strings"),
              ("queue_size", "2.5", "must be a whole number"), ("chunk_size_kb", "1048577", "must be in"),
              ("split_size_mb", "abc", "must be a whole number")]),
            ("bad_rec_3", {"bag": "/tmp/x.bag", "topics": ["/a", 5], "queue_size": True, "split_size_mb": 1048577},
             [("topics[1]", "5", "must be a string"), ("queue_size", "true", "must be a whole number"),
              ("split_size_mb", "1048577", "must be in")]),
        ]
        wrong, cases = [], 0
        for name, params, expected in runs:
            status, out = self.run_bad("bag_recorder", name, {}, params)
            wrong += self.missing_lines(name, status, out, [("/%s/%s" % (name, k), v, says) for k, v, says in expected])
            cases += len(expected)
        name = "bad_rec_path"
        status, out = self.run_bad("bag_recorder", name, {}, {"bag": "/nonexistent/folder/run.bag", "topics": ["/a"]})
        if status != 1 or not any("[FATAL]" in line and "cannot write /nonexistent/folder/run.bag" in line
                                  for line in out.splitlines()):
            wrong.append("%s: exited %s, expected 1 with 'cannot write':\n%s" % (name, status, out))
        self.assertEqual(wrong, [], "\n".join(wrong))
        print("bag_recorder: bad-parameter cases tried: %d" % (cases + 1))


if __name__ == "__main__":
    rospy.init_node("test_bad_params")
    rostest.rosrun("catamaran_sim", "test_bad_params", BadParams)
