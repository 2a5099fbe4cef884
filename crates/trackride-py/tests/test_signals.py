"""Ctrl-C during a long call: the computation stops and KeyboardInterrupt is raised."""

import os
import signal
import threading
import time

import trackride
from conftest import DATA


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_a_long_transient_stops_on_ctrl_c(a1):
    # 40 km/h over a 2 km profile would take many seconds; the interrupt comes after 0.3 s.
    started = time.perf_counter()
    timer = interrupt_after(0.3)
    try:
        trackride.transient(a1, model="IV", speed_kmh=5, obstacle="semicircle", height=0.2, duration=3000,
                            output_interval=0.01)
    except KeyboardInterrupt:
        pass
    else:
        raise AssertionError("the run finished: no interrupt seen")
    finally:
        timer.cancel()
    assert time.perf_counter() - started < 5.0


def test_a_sweep_stops_on_ctrl_c():
    s = trackride.study(DATA / "sweep_slow.toml")
    started = time.perf_counter()
    timer = interrupt_after(0.3)
    try:
        s.run()
    except KeyboardInterrupt:
        pass
    else:
        raise AssertionError("the sweep finished: no interrupt seen")
    finally:
        timer.cancel()
    assert time.perf_counter() - started < 5.0
