"""Issue 7's cheap parts, for every FMU in dist/: valgrind memcheck over one short run, flat
resident memory over instantiate/free cycles, eight threads stepping at once. (The random
FMI call sequences run in `cargo test`: every FMU crate gets that test from `export_fmi2!`.
Full sizes: `scripts/harden BUDGET`.)"""

from __future__ import annotations

import hardening


def test_memcheck_short_run_is_clean(unpacked):
    r = hardening.memcheck(unpacked, steps=50, h=unpacked.md.step_size)
    assert r["returncode"] == 0, r["stderr_tail"]
    assert r["errors"] == 0 and r["definitely_lost"] == 0, r["stderr_tail"]
    assert "0 failures" in r["stdout"], r


def test_resident_memory_flat_over_instantiate_free_cycles(unpacked):
    rows = hardening.rss_over_cycles(unpacked, cycles=2000)
    assert len(rows) == 10, rows
    # The first cycles warm the allocator up (pages touched once); over the second half
    # nothing may grow: a leak of even one small allocation per cycle would show as KiBs.
    half = rows[len(rows) // 2 - 1]
    growth = rows[-1][1] - half[1]
    assert growth <= 8, f"RSS grew by {growth} KiB over cycles {half[0]}..{rows[-1][0]}: {rows}"


def test_eight_threads_give_the_sequential_results(unpacked):
    md = unpacked.md
    seconds = min(2.0, md.stop_time - md.start_time)
    par, seq = hardening.threaded_runs(unpacked, threads=8, seconds=seconds, h=md.step_size)
    assert par == seq
