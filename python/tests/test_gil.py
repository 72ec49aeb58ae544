"""The GIL is released while planning: two threads are inside solve() at the same time.

The planner's test hook makes each solve wait, with the GIL released, until two solves are
inside at once; if solve() held the GIL the second thread could never enter and the rendezvous
would not be met (the hook gives up after 60 s and the test fails). No timing decides it."""

import threading

import numpy as np

from proxemics import planning

from conftest import assert_bits_equal
from test_social import field

BOX = ((0.0, 0.0), (5.0, 5.0))


def test_two_threads_plan_at_once():
    planner = planning.Trrt(field(), bounds=BOX,
                            settings=planning.TrrtSettings(max_iterations=20000))
    alone = [planner.solve((0.5, 0.5), (4.5, 4.5), seed=s).path for s in (1, 2)]
    results = [None, None]

    def run(k):
        results[k] = planner.solve((0.5, 0.5), (4.5, 4.5), seed=k + 1)

    planning._set_rendezvous(2)
    try:
        threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        met = planning._rendezvous_met()
    finally:
        planning._set_rendezvous(0)
    assert met == 2
    for k in range(2):  # one planner shared by two threads: the same plans as alone
        assert results[k].solved
        assert_bits_equal(results[k].path, alone[k])
    assert not np.array_equal(alone[0], alone[1])
