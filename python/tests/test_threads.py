# Threads: results do not depend on the thread limit or on another Python
# thread evaluating at the same time, and evaluate() releases the GIL.
import sys
import threading
import time

import numpy as np
import pytest

import ubot


@pytest.fixture(scope="module")
def oracle():
    return ubot.Oracle("worm-8", controller="wave", seconds=2)


def spread(oracle, n, seed):
    rng = np.random.default_rng(seed)
    lo = np.array([g[1] for g in oracle.gene_ranges])
    hi = np.array([g[2] for g in oracle.gene_ranges])
    return lo + (hi - lo) * rng.random((n, oracle.gene_count))


def same(a, b):
    return all(np.array_equal(x, y) for x, y in [(a.cog, b.cog), (a.distance, b.distance), (a.failed, b.failed),
                                                  (a.mean_contacts, b.mean_contacts)])


def test_the_thread_limit_does_not_change_the_bits(oracle):
    genes = spread(oracle, 10, 1)
    one = oracle.evaluate(genes, threads=1)
    assert same(one, oracle.evaluate(genes, threads=2))
    assert same(one, oracle.evaluate(genes))


def test_two_python_threads_get_their_own_results(oracle):
    batches = [spread(oracle, 6, 2), spread(oracle, 9, 3)]
    alone = [oracle.evaluate(g, threads=1) for g in batches]
    together = [None, None]
    start = threading.Barrier(2)

    def work(i):
        start.wait()
        together[i] = oracle.evaluate(batches[i], threads=1)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert same(alone[0], together[0]) and same(alone[1], together[1])


def progress_during(call):
    """Increments a Python thread made while `call` ran on this thread.

    The switch interval is made so long that the interpreter never takes the
    GIL away from this thread: the other thread can then run during the call
    only if the call itself releases the GIL."""
    state = {"in_call": False, "during": 0, "ticks": 0, "stop": False}
    started = threading.Event()

    def count():
        started.set()
        while not state["stop"]:
            state["ticks"] += 1
            if state["in_call"]:
                state["during"] += 1
            time.sleep(0.001)  # without the GIL

    old = sys.getswitchinterval()
    counter = threading.Thread(target=count)
    counter.start()
    started.wait()
    try:
        sys.setswitchinterval(1000.0)
        state["in_call"] = True
        call()
        state["in_call"] = False
    finally:
        sys.setswitchinterval(old)
        state["stop"] = True
        counter.join()
    return state["during"]


def test_evaluate_releases_the_gil(oracle):
    genes = spread(oracle, 16, 4)
    assert progress_during(lambda: oracle.evaluate(genes, threads=1)) > 0


def test_a_call_that_holds_the_gil_gets_no_progress():
    # The control: pure Python holds the GIL, so the same measure gives 0.
    assert progress_during(lambda: sum(i * i for i in range(3_000_000))) == 0
