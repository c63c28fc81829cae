#!/usr/bin/env python3
"""rostest: bad environment parameters make environment_node exit with status 2 at start-up,
with a line naming each parameter, its value and the allowed range; at run time
dynamic_reconfigure refuses bad values (negative, NaN) with an error naming them, keeps and
returns the last good values, and applies good ones from the next odometry message."""
import math
import subprocess
import time
import unittest

import dynamic_reconfigure.client
import rospy
import rostest
from geometry_msgs.msg import Vector3Stamped
from rosgraph_msgs.msg import Log

NS = "/catamaran"


def run_node(name, params):
    args = ["rosrun", "catamaran_sim", "environment_node", "__name:=" + name]
    args += ["_%s:=%s" % kv for kv in params.items()]
    return subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)


class EnvironmentParams(unittest.TestCase):
    def test_out_of_range_and_nan(self):
        r = run_node("bad_env", {"wind/speed": "-1.0", "waves/peak_period": "0.0", "current/speed": "nan",
                                 "wind/reference_height": "1000.0"})
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("/bad_env/wind/speed = -1: must be in [0, 60] [m/s]", r.stdout)
        self.assertIn("/bad_env/waves/peak_period = 0: must be in (0, 30] [s]", r.stdout)
        self.assertIn("/bad_env/current/speed = nan: must be in [0, 10] [m/s]", r.stdout)
        self.assertIn("/bad_env/wind/reference_height = 1000: must be in [0.5, 100] [m]", r.stdout)

    def test_spectra_without_energy_and_breaking_seas(self):
        r = run_node("no_energy", {"wind/gusts": "true", "wind/speed": "0.0"})
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("/no_energy/wind/gusts = true: the gust spectrum scales with the mean speed and has no energy",
                      r.stdout)
        r = run_node("no_energy_band", {"waves/significant_height": "0.5", "waves/peak_period": "3.0",
                                        "waves/min_frequency_ratio": "0.95", "waves/max_frequency_ratio": "1.05"})
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("max_frequency_ratio = 0.95, 1.05: a band that holds >= 90 %", r.stdout)
        r = run_node("breaking", {"waves/significant_height": "3.0", "waves/peak_period": "2.0"})
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("/breaking/waves/significant_height = 3: <= 0.416", r.stdout)

    def test_wrong_type_and_unknown_key(self):
        r = run_node("bad_env_keys", {"wind/gusts": "maybe", "waves/sped": "3.0", "waves/spectrum": "jonswop"})
        self.assertEqual(r.returncode, 2, r.stdout)
        self.assertIn("/bad_env_keys/wind/gusts = maybe: must be true or false", r.stdout)
        self.assertIn("/bad_env_keys/waves/sped = (set): unknown key", r.stdout)
        self.assertIn("/bad_env_keys/waves/spectrum = jonswop: must be one of jonswap | pierson_moskowitz",
                      r.stdout)

    @classmethod
    def setUpClass(cls):
        cls.wind = None
        cls.errors = []
        rospy.Subscriber(NS + "/wind", Vector3Stamped, cls._on_wind, queue_size=10)
        rospy.Subscriber("/rosout", Log, lambda m: m.level >= Log.ERROR and cls.errors.append(m.msg))
        cls.client = dynamic_reconfigure.client.Client(NS + "/environment_node", timeout=30)

    @classmethod
    def _on_wind(cls, m):
        cls.wind = m

    def wind_after(self, t):
        """The wind of the first message stamped later than sim time t (+ a margin)."""
        deadline = time.time() + 20
        while time.time() < deadline:
            w = self.wind
            if w is not None and w.header.stamp > t + rospy.Duration(0.1):
                return w.vector
            time.sleep(0.01)
        raise AssertionError("no wind after t = %.2f s" % t.to_sec())

    def test_refuses_bad_values_and_applies_good_ones(self):
        c = self.client.get_configuration(timeout=20)
        self.assertEqual(c["wind_speed"], 5.0, "the server starts from the node's parameters")
        self.assertEqual(c["wind_direction_from_deg"], 90.0)
        before = self.wind_after(rospy.Time.now())
        self.assertLess(before.x, -3.5)

        for bad in (-3.0, float("nan")):
            c = self.client.update_configuration({"wind_speed": bad})
            self.assertEqual(c["wind_speed"], 5.0, "refused %r: the old value is returned" % bad)
            after = self.wind_after(rospy.Time.now())
            self.assertEqual(after.x, before.x, "refused %r: the wind is unchanged" % bad)
            self.assertEqual(self.client.get_configuration(timeout=20)["wind_speed"], 5.0)
        deadline = time.time() + 10
        want = ["refused wind_speed = -3: must be in [0, 60] [m/s]", "refused wind_speed = nan: must be in [0, 60] [m/s]"]
        while time.time() < deadline and not all(any(w in e for e in self.errors) for w in want):
            time.sleep(0.05)
        for w in want:
            self.assertTrue(any(w in e for e in self.errors), "no error '%s' in %s" % (w, self.errors))

        c = self.client.update_configuration({"wind_speed": 7.0, "current_speed": 0.5,
                                              "current_direction_to_deg": 90.0})
        self.assertEqual(c["wind_speed"], 7.0)
        after = self.wind_after(rospy.Time.now())
        self.assertAlmostEqual(after.x / before.x, 7.0 / 5.0, places=12)
        print("[ measured ] wind %.4f -> %.4f m/s (x); refused -3 and nan" % (before.x, after.x))


if __name__ == "__main__":
    rospy.init_node("test_environment_params")
    rostest.rosrun("catamaran_sim", "environment_params", EnvironmentParams)
