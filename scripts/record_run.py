#!/usr/bin/env python3
"""Records a whole simulation run to a bag, from t = 0 (simulation.launch, record:=true).

The dynamics node starts paused. This node waits until the set of topics under ~namespace (and
/tf, /tf_static, /clock, /diagnostics) has stopped changing, starts `bag_recorder` on exactly
those topics (rosbag record would drop messages of a run faster than real time: it queues
100 per topic and handles none before sim time is non-zero), waits until the recorder
subscribes to each of them and every node of the run is connected to its inputs, then
un-pauses the simulation (~pause_service, std_srvs/SetBool
false). On shutdown it stops the recorder with SIGINT, so the bag is closed whole. Exits 1 if the recorder does not come up within ~timeout wall seconds."""
import os
import signal
import subprocess
import time

from xmlrpc.client import ServerProxy

import rosgraph
import rospy
from std_srvs.srv import SetBool

EXTRA = ("/tf", "/tf_static", "/clock", "/diagnostics")


def bag_files(path, split_mb):
    """The files a recording to `path` wrote, in order: `path` itself, or with ~split_size_mb > 0
    its parts stem_0.bag, stem_1.bag, ... (as rosbag record --split names them)."""
    if not split_mb:
        return [path] if os.path.exists(path) else []
    stem = path[:-4] if path.endswith(".bag") else path
    files = []
    while os.path.exists("%s_%d.bag" % (stem, len(files))):
        files.append("%s_%d.bag" % (stem, len(files)))
    return files


def state(master):
    publishers, subscribers, _ = master.getSystemState()
    return publishers, subscribers


def unconnected(master, namespace, caller):
    """(node, topic) pairs of the graph not wired yet: every subscriber of a published topic of
    the namespace (or /tf, /clock, ...) must have an inbound connection on it."""
    pubs, subs = state(master)
    published = {t for t, nodes in pubs if nodes and (t.startswith(namespace + "/") or t in EXTRA)}
    wanted = {}
    for topic, nodes in subs:
        if topic in published:
            for node in nodes:
                wanted.setdefault(node, set()).add(topic)
    missing = []
    for node, topics in wanted.items():
        try:
            _, _, bus = ServerProxy(master.lookupNode(node)).getBusInfo(caller)
        except Exception:  # a node going away or not answering yet
            missing += [(node, t) for t in topics]
            continue
        connected = {c[4] for c in bus if c[2] == "i" and (len(c) < 6 or c[5])}
        missing += [(node, t) for t in sorted(topics - connected)]
    return missing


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
    rospy.set_param(recorder + "/topics", topics)
    rospy.set_param(recorder + "/bag", bag)
    if rospy.has_param("~chunk_size_kb"):  # else the recorder's own default (rosbag's 768 kB)
        rospy.set_param(recorder + "/chunk_size_kb", int(rospy.get_param("~chunk_size_kb")))
    if rospy.has_param("~split_size_mb"):  # else one file
        rospy.set_param(recorder + "/split_size_mb", int(rospy.get_param("~split_size_mb")))
    manager = rospy.get_param("~nodelet_manager", "")
    if manager:
        # nodelets:=true: the recorder is a nodelet of the suite, on its stepping thread, so that
        # it keeps pace with the run; the suite unloads it (closing the bag) when the run ends.
        from nodelet.srv import NodeletLoad, NodeletUnload
        rospy.wait_for_service(manager + "/load_nodelet", timeout)
        r = rospy.ServiceProxy(manager + "/load_nodelet", NodeletLoad)(
            recorder, "catamaran_sim/BagRecorderNodelet", [], [], [], "")
        if not r.success:
            raise SystemExit("record_run: %s could not load the recorder nodelet" % manager)

        def stop(*_):
            try:
                rospy.ServiceProxy(manager + "/unload_nodelet", NodeletUnload)(recorder)
            except (rospy.ServiceException, rospy.ROSException):
                pass  # the suite has ended and unloaded it
    else:
        proc = subprocess.Popen(["rosrun", "catamaran_sim", "bag_recorder", "__name:=" + base])

        def stop(*_):
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
                proc.wait(timeout=30)

    rospy.on_shutdown(stop)
    while not manager and not rospy.is_shutdown():
        _, subs = state(master)
        listened = {t for t, nodes in subs if recorder in nodes}
        missing = [t for t in topics if t not in listened]
        if not missing:
            break
        if proc.poll() is not None or time.monotonic() > deadline:
            stop()
            raise SystemExit("record_run: the recorder does not record %s" % ", ".join(missing))
        time.sleep(0.1)
    # Subscribed is not yet connected: wait until every subscriber of the run, the recorder
    # among them, has an inbound connection on each topic it takes (its bus information, as
    # `rosnode info` shows it), so that no node misses the first messages either.
    while not rospy.is_shutdown():
        missing = unconnected(master, namespace, rospy.get_name())
        if not missing:
            break
        if (not manager and proc.poll() is not None) or time.monotonic() > deadline:
            stop()
            raise SystemExit("record_run: not connected: %s" % ", ".join("%s <- %s" % m for m in missing[:10]))
        time.sleep(0.05)
    rospy.ServiceProxy(service, SetBool)(False)
    rospy.loginfo("record_run: recording %d topics to %s; simulation started", len(topics), bag)
    # The recorder ending on its own (a later file of a split could not be opened) ends the run:
    # this node is required. A recorder stopped by SIGINT with the launch exits 0.
    while not rospy.is_shutdown():
        if not manager and proc.poll() is not None and proc.returncode != 0:
            rospy.logfatal("record_run: bag_recorder exited with code %d during the run: ending it", proc.returncode)
            raise SystemExit(1)
        time.sleep(0.2)
    stop()


if __name__ == "__main__":
    main()
