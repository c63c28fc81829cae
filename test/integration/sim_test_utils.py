"""Helpers shared by the rostests: frame conversions written independently of the C++ header
(REP 103 ENU/FLU <-> Fossen NED/FRD), waiting on topics in sim time, diagnostics lookup."""
import math
import os
import signal
import subprocess
import tempfile
import time

import rospy


def quat_mul(a, b):
    """Hamilton product of quaternions (w, x, y, z)."""
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


S = math.sqrt(0.5)
Q_ENU_NED = (0.0, S, S, 0.0)   # NED vectors -> ENU: (x, y, z) -> (y, x, -z)
Q_FLU_FRD = (0.0, 1.0, 0.0, 0.0)  # FRD vectors -> FLU: (x, y, z) -> (x, -y, -z)


def conj(q):
    return (q[0], -q[1], -q[2], -q[3])


def odom_to_fossen(odom):
    """nav_msgs/Odometry (world ENU, base_link FLU) -> (eta, nu) in NED/FRD, Euler zyx."""
    p = odom.pose.pose.position
    o = odom.pose.pose.orientation
    q_enu_flu = (o.w, o.x, o.y, o.z)
    q = quat_mul(quat_mul(conj(Q_ENU_NED), q_enu_flu), Q_FLU_FRD)  # q_NED<-FRD
    w, x, y, z = q
    phi = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    theta = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    psi = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    t = odom.twist.twist
    eta = [p.y, p.x, -p.z, phi, theta, psi]
    nu = [t.linear.x, -t.linear.y, -t.linear.z, t.angular.x, -t.angular.y, -t.angular.z]
    return eta, nu


def ros_yaw(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def wait_for(predicate, wall_timeout, what):
    """Polls predicate() every 10 ms of wall time; fails the caller with `what` on timeout."""
    deadline = time.time() + wall_timeout
    while time.time() < deadline and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(0.01)
    raise AssertionError("timed out after %.0f s waiting for %s" % (wall_timeout, what))


def diag_values(array_msg, name_part):
    """{key: value} of the first DiagnosticStatus whose name contains name_part, and its level."""
    for s in array_msg.status:
        if name_part in s.name:
            return {kv.key: kv.value for kv in s.values}, s.level, s.message
    return None, None, None


# ---- fault tests: the graph, node processes, /rosout, finiteness -------------------------------

def start_when_wired(namespace="/catamaran", wall_timeout=60.0):
    """Waits until every subscriber of the namespace's topics (this test's among them) is
    connected to its publishers, as scripts/record_run.py does before recording, then
    un-pauses the dynamics node (launched with ~start_paused)."""
    import os
    import sys
    import rosgraph
    from std_srvs.srv import SetBool
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
    from record_run import unconnected  # noqa: E402
    service = namespace + "/dynamics_node/pause"
    rospy.wait_for_service(service, wall_timeout)
    master = rosgraph.Master(rospy.get_name())
    wait_for(lambda: not unconnected(master, namespace, rospy.get_name()), wall_timeout, "the graph to be wired")
    rospy.ServiceProxy(service, SetBool)(False)


def node_pid(name):
    """The process id of a running node, from its own XML-RPC API."""
    import rosgraph
    from xmlrpc.client import ServerProxy
    uri = rosgraph.Master(rospy.get_name()).lookupNode(name)
    code, _, pid = ServerProxy(uri).getPid(rospy.get_name())
    if code != 1:
        raise AssertionError("%s does not answer getPid" % name)
    return pid


def node_alive(name):
    try:
        import os
        os.kill(node_pid(name), 0)
        return True
    except Exception:  # not registered, not answering, or the process is gone
        return False


def start_node(node_type, name, namespace, log_path):
    """Starts a node of this package (its private parameters are still on the server, so it
    comes back as it was launched); returns the Popen. The caller stops it."""
    import ctypes
    import os
    import signal
    import subprocess
    env = dict(os.environ, ROS_NAMESPACE=namespace)
    log = open(log_path, "w")

    def die_with_parent():  # the node must not outlive a test that is killed
        ctypes.CDLL("libc.so.6").prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    return subprocess.Popen(["rosrun", "catamaran_sim", node_type, "__name:=" + name], env=env,
                            stdout=log, stderr=subprocess.STDOUT, preexec_fn=die_with_parent)


def stop_process(proc):
    import signal
    if proc is not None and proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except Exception:
            proc.kill()


class Rosout:
    """Every /rosout line with its wall arrival time, for counting lines per node and window."""

    def __init__(self):
        import threading
        from rosgraph_msgs.msg import Log
        self.lock = threading.Lock()
        self.lines = []  # (wall time, Log)
        self.sub = rospy.Subscriber("/rosout", Log, self._add, queue_size=None)

    def _add(self, m):
        with self.lock:
            self.lines.append((time.time(), m))

    def select(self, node=None, level=None, contains=None, since=0.0, until=float("inf"), exclude=()):
        with self.lock:
            return [m for w, m in self.lines if since <= w < until and (node is None or m.name == node) and
                    (level is None or m.level == level) and (contains is None or contains in m.msg) and
                    m.name not in exclude]


class NodeDiagnostics:
    """Every /diagnostics status of one node (whose name contains `name_part`) with its wall
    arrival time."""

    def __init__(self, name_part):
        import threading
        from diagnostic_msgs.msg import DiagnosticArray
        self.name_part = name_part
        self.lock = threading.Lock()
        self.samples = []  # (wall time, {key: value})
        self.sub = rospy.Subscriber("/diagnostics", DiagnosticArray, self._add, queue_size=None)

    def _add(self, arr):
        values, _, _ = diag_values(arr, self.name_part)
        if values is not None:
            with self.lock:
                self.samples.append((time.time(), values))

    def latest(self):
        with self.lock:
            return self.samples[-1][1] if self.samples else None

    def after(self, wall, wall_timeout=5.0):
        """(arrival, values) of the first sample that arrived after `wall`."""
        def got():
            with self.lock:
                return [x for x in self.samples if x[0] > wall]
        wait_for(got, wall_timeout, "diagnostics of %s" % self.name_part)
        return got()[0]


def non_finite(msg, path=""):
    """The first non-finite float in a message (recursively), as 'field = value', or None."""
    if isinstance(msg, float):
        return None if math.isfinite(msg) else "%s = %r" % (path, msg)
    if isinstance(msg, (list, tuple)):
        for i, v in enumerate(msg):
            bad = non_finite(v, "%s[%d]" % (path, i))
            if bad:
                return bad
        return None
    for slot in getattr(msg, "__slots__", ()):
        bad = non_finite(getattr(msg, slot), path + "." + slot if path else slot)
        if bad:
            return bad
    return None


class Recorder:
    """Every message of some topics with its wall arrival time; with all_of=NAMESPACE, every
    topic published under it (message classes from the master), each checked for non-finite
    numbers as it arrives (the first one per topic kept in .bad)."""

    def __init__(self, topics=(), all_of=None, keep=None):
        import threading
        self.lock = threading.Lock()
        self.msgs, self.bad, self.counts = {}, {}, {}
        self.keep = keep  # topics whose messages are stored (None: all)
        for name, typ in topics:
            self._subscribe(name, typ)
        if all_of:
            import rosgraph
            import roslib.message
            for name, typ in rosgraph.Master(rospy.get_name()).getTopicTypes():
                if name.startswith(all_of + "/") and name not in self.msgs:
                    self._subscribe(name, roslib.message.get_message_class(typ))

    def _subscribe(self, name, typ):
        self.msgs[name] = []
        self.counts[name] = 0
        rospy.Subscriber(name, typ, lambda m, n=name: self._add(n, m), queue_size=None)

    def _add(self, name, m):
        bad = non_finite(m)
        with self.lock:
            self.counts[name] += 1
            if bad and name not in self.bad:
                self.bad[name] = bad
            if self.keep is None or name in self.keep:
                self.msgs[name].append((time.time(), m))

    def last(self, name):
        with self.lock:
            return self.msgs[name][-1][1] if self.msgs[name] else None

    def since(self, name, wall):
        with self.lock:
            return [(w, m) for w, m in self.msgs[name] if w >= wall]

    def stamps(self, name):
        with self.lock:
            return [m.header.stamp.to_nsec() for _, m in self.msgs[name]]


def lockstep_problems(rec, odom, answers, t0, t1, step, period=None):
    """Within sim time (t0, t1]: the odometry stamps are every `step` without a gap or repeat,
    and each topic of `answers` carries exactly those stamps (or, with `period`, exactly the
    multiples of it among them). Returns (number of odometry stamps, list of problems)."""
    window = sorted(s for s in rec.stamps(odom) if t0 * 1e9 < s <= t1 * 1e9)
    problems = []
    if len(window) < 0.9 * (t1 - t0) / step:
        problems.append("only %d odometry stamps in (%.2f, %.2f] s" % (len(window), t0, t1))
        return len(window), problems
    if {b - a for a, b in zip(window, window[1:])} != {int(round(step * 1e9))}:
        problems.append("odometry stamps not every step in (%.2f, %.2f] s" % (t0, t1))
    for name in answers:
        want = [s for s in window if period is None or s % int(round(period * 1e9)) == 0]
        got = [s for s in rec.stamps(name) if window[0] <= s <= window[-1]]
        if got != want:
            missing = sorted(set(want) - set(got))[:3]
            problems.append("%s: %d stamps, %d wanted (missing e.g. %s)" % (name, len(got), len(want), missing))
    return len(window), problems


def start_rostest(who, args, tmp):
    """Starts `rostest catamaran_sim ARGS...` with a ROS_HOME of its own under `tmp`, so that
    runs may overlap; returns its Popen (output captured)."""
    cmd = ["rostest", "catamaran_sim"] + args
    print("%s: %s" % (who, " ".join(cmd)), flush=True)
    env = dict(os.environ, ROS_HOME=tempfile.mkdtemp(prefix="ros_home_", dir=tmp))
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)


def finish_rostest(run, out, what):
    """Waits for a start_rostest run; unless it passed and wrote `out`, prints the end of its
    output and fails the test with `what`."""
    text = run.communicate()[0]
    if run.returncode != 0 or not os.path.exists(out):
        print(text[-6000:])
        raise SystemExit(what + " failed")


def interrupt_rostest(run):
    """Stops a start_rostest run: on SIGINT rostest shuts its launch down."""
    run.send_signal(signal.SIGINT)
    run.communicate()
