"""Scratch buffers: the same memory again for a call of the same or smaller size, new memory
only when a call needs more, one buffer per name."""

from __future__ import annotations

import numpy as np

from shadelab.scratch import Scratch, array_in


def test_a_name_keeps_its_memory_until_a_bigger_array_is_asked_for() -> None:
    scratch = Scratch()
    first = scratch.array("clip", (100, 4))
    assert first.shape == (100, 4) and first.dtype == np.float64 and first.flags.c_contiguous
    first[...] = 7.0
    again = scratch.array("clip", (100, 4))
    assert np.shares_memory(first, again) and (again == 7.0).all()  # not cleared: np.empty
    smaller = scratch.array("clip", (30,), np.int32)
    assert np.shares_memory(first, smaller) and smaller.shape == (30,)
    bigger = scratch.array("clip", (200, 4))
    assert not np.shares_memory(first, bigger) and bigger.shape == (200, 4)
    assert np.shares_memory(bigger, scratch.array("clip", (200, 4)))


def test_names_do_not_share_memory_and_empty_arrays_work() -> None:
    scratch = Scratch()
    a, b = scratch.array("a", (10, 3)), scratch.array("b", (10, 3))
    assert not np.shares_memory(a, b)
    assert scratch.array("c", (0, 4, 3)).shape == (0, 4, 3)


def test_array_in_without_a_scratch_is_a_new_array_each_time() -> None:
    a, b = array_in(None, "x", (5, 2), np.int32), array_in(None, "x", (5, 2), np.int32)
    assert a.shape == (5, 2) and a.dtype == np.int32 and not np.shares_memory(a, b)
    scratch = Scratch()
    assert np.shares_memory(array_in(scratch, "x", (5, 2)), array_in(scratch, "x", (5, 2)))
