#!/usr/bin/env python3
"""Records a whole simulation run to a bag, from t = 0 (simulation.launch, record:=true).

The dynamics node starts paused. This node waits until the set of topics under ~namespace (and
/tf, /tf_static, /clock, /diagnostics) has stopped changing, starts `rosbag record` on exactly
those topics (a regex would wait for sim time to move before it looks for topics), waits until
the recorder subscribes to each of them, then un-pauses the simulation (~pause_service,
std_srvs/SetBool false; after its first steps it is paused again for 1.5 s while rosbag,
which handles messages only once sim time is non-zero, catches up). On shutdown it stops the recorder with SIGINT, so the bag is closed
whole. Exits 1 if the recorder does not come up within ~timeout wall seconds."""
import signal
import subprocess
import time

import rosgraph
import rospy
from rosgraph_msgs.msg import Clock
from std_srvs.srv import SetBool

EXTRA = ("/tf", "/tf_static", "/clock", "/diagnostics")


def state(master):
    publishers, subscribers, _ = master.getSystemState()
    return publishers, subscribers


def main():
    rospy.init_node("record_run")
    namespace = rospy.get_param("~namespace", "/catamaran").rstrip("/")
    bag = rospy.get_param("~bag")
    service = rospy.get_param("~pause_service", namespace + "/dynamics_node/pause")
    timeout = float(rospy.get_param("~timeout", 60.0))  # [s] wall
    master = rosgraph.Master(rospy.get_name())
    rospy.wait_for_service(service, timeout)
    deadline = time.monotonic() + timeout

    # Every node advertises its topics at start-up: wait until the list holds still for 1 s.
    topics, since = None, time.monotonic()
    while time.monotonic() - since < 1.0:
        pubs, _ = state(master)
        now = sorted(t for t, nodes in pubs if nodes and (t.startswith(namespace + "/") or t in EXTRA))
        if now != topics:
            topics, since = now, time.monotonic()
        if time.monotonic() > deadline:
            raise SystemExit("record_run: the topics did not settle")
        time.sleep(0.1)
    base = rospy.get_name().rsplit("/", 1)[-1] + "_bag"
    recorder = rospy.get_namespace() + base  # the full name, as the master lists it
    proc = subprocess.Popen(["rosbag", "record", "-O", bag, "__name:=" + base] + topics)

    def stop(*_):
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=30)

    rospy.on_shutdown(stop)
    while not rospy.is_shutdown():
        _, subs = state(master)
        listened = {t for t, nodes in subs if recorder in nodes}
        missing = [t for t in topics if t not in listened]
        if not missing:
            break
        if time.monotonic() > deadline:
            stop()
            raise SystemExit("record_run: the recorder does not record %s" % ", ".join(missing))
        time.sleep(0.1)
    # rosbag subscribes at once but handles messages only once sim time is valid (non-zero),
    # and its subscriber queues hold 100 messages: let the simulation take its first steps,
    # pause it while the recorder starts handling them, then let it run.
    pause = rospy.ServiceProxy(service, SetBool)
    started = []
    clock_sub = rospy.Subscriber("/clock", Clock, lambda m: started.append(m.clock.to_sec() > 0))
    pause(False)
    while not any(started) and not rospy.is_shutdown() and time.monotonic() < deadline:
        time.sleep(0.001)
    pause(True)
    clock_sub.unregister()
    time.sleep(1.5)
    pause(False)
    rospy.loginfo("record_run: recording %d topics to %s; simulation started", len(topics), bag)
    rospy.spin()
    stop()


if __name__ == "__main__":
    main()
