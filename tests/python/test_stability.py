"""Reference counts and memory over many process() calls; concurrent calls from threads."""

import gc
import sys
import threading

import numpy as np

import quadwalk
from conftest import SOURCE, dog_file

FOLDER = SOURCE / "sample_trials" / "dog1" / "trial_01"


def rss_kb() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def test_memory_and_refcounts_stable_over_10000_process_calls():
    trial = quadwalk.read_trial(FOLDER)
    dog = quadwalk._quadwalk.load_dog(str(dog_file("dog1")))
    refs_trial, refs_dog = sys.getrefcount(trial._core), sys.getrefcount(dog)

    # A coarse model (the binding's memory is under test, not the numerics): 30% less time.
    coarse = {"model": {"increments_per_theta": 8, "scan_points": 16}}

    def calls(n):
        for i in range(n):
            r = quadwalk.process(trial, dog, **coarse)
            r.summary
            if i % 10 == 0:
                r.com.series["vx_mps"]  # the views and their owner (every 10th: time)
        gc.collect()

    calls(100)  # allocator pools warmed
    before = rss_kb()
    calls(10_000)
    after = rss_kb()
    # A leak of one Result (its stage outputs: ~100 kB) per call would be ~1 GB.
    # Counted outside the asserts: pytest's assertion rewriting holds references of its own.
    refs_trial_after, refs_dog_after = sys.getrefcount(trial._core), sys.getrefcount(dog)
    assert after - before < 20_000, (before, after)
    assert refs_trial_after == refs_trial
    assert refs_dog_after == refs_dog


def test_arrays_keep_their_result_alive():
    r = quadwalk.process(FOLDER, dog_file("dog1"))
    vx = r.com.series["vx_mps"]
    copy = vx.copy()
    del r
    gc.collect()
    np.testing.assert_array_equal(vx, copy)


def test_concurrent_process_calls_give_the_serial_results():
    folders = [SOURCE / "sample_trials" / d / t for d, t in
               [("dog1", "trial_01"), ("dog2", "trial_02"), ("dog3", "trial_03"), ("dog4", "trial_04")]]
    dogs = [dog_file(f.parent.name) for f in folders]
    trials = [quadwalk.read_trial(f) for f in folders]
    serial = [quadwalk.process(t, d).summary for t, d in zip(trials, dogs)]
    got = {}
    errors = []

    def work(k):
        try:
            for i in range(10):
                j = (k + i) % len(trials)
                got.setdefault(j, []).append(quadwalk.process(trials[j], dogs[j]).summary)
        except Exception as e:  # reported below, on the main thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    assert sum(len(v) for v in got.values()) == 40
    for j, results in got.items():
        for s in results:
            assert s.keys() == serial[j].keys()
            for k, v in serial[j].items():
                assert (s[k] == v) or (s[k] != s[k] and v != v), (j, k)
