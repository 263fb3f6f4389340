"""Many instances: 1000 load/instantiate/free/unload cycles, and instances stepped in parallel threads,
for each gear FMU (FlexGear.fmu, FlexGearLanding.fmu; docs/FMU.md §3)."""

import gc
import shutil
import threading

import numpy as np
import pytest

from fmu_harness import CapturedLog, Fmu, fresh_extraction, grid

CYCLES = 1000
# Python's allocator and ctypes caches grow for the first few hundred cycles of this loop (1.1 MiB
# over 500 cycles with a C Reference FMU), then stay flat (≤ 24 KiB per 500 cycles, measured).
WARM_UP_CYCLES = 500
# Resident-set growth allowed over the 500 cycles after warm-up: 1 MiB is 2 KiB a cycle, less
# than one leaked instance (state vectors, variable buffers, names) would cost.
RSS_GROWTH_BOUND = 1024 * 1024


def resident_set_size() -> int:
    with open("/proc/self/statm") as statm:
        pages = int(statm.read().split()[1])
    return pages * 4096


def mapped(path: str) -> bool:
    with open("/proc/self/maps") as maps:
        return path in maps.read()


@pytest.fixture
def private_copy(gear_fmu_path, gear_fmu_validates):
    """The gear FMU extracted into a directory no other test loads from."""
    unzipdir = fresh_extraction(gear_fmu_path)
    yield Fmu(gear_fmu_path, unzipdir, validate=gear_fmu_validates)
    shutil.rmtree(unzipdir, ignore_errors=True)


def one_cycle(fmu: Fmu, log: CapturedLog) -> float:
    slave = fmu.slave()  # dlopen
    slave.instantiate(callbacks=log.callbacks)
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    roll = slave.getReal([fmu.vr("fuselage.roll")])[0]
    slave.terminate()
    slave.freeInstance()  # fmi2FreeInstance, then dlclose
    return roll


def test_thousand_load_instantiate_free_unload_cycles(private_copy):
    identifier = private_copy.description.coSimulation.modelIdentifier
    library = f"{private_copy.unzipdir}/binaries/linux64/{identifier}.so"
    log = CapturedLog()
    rolls = [one_cycle(private_copy, log) for _ in range(WARM_UP_CYCLES)]
    gc.collect()
    before = resident_set_size()
    rolls += [one_cycle(private_copy, log) for _ in range(CYCLES - WARM_UP_CYCLES)]
    gc.collect()
    growth = resident_set_size() - before
    assert log.errors() == []
    assert len(set(rolls)) == 1, "every fresh load must give the same first step"
    assert growth < RSS_GROWTH_BOUND, f"RSS grew by {growth / 1024:.0f} KiB over {CYCLES - WARM_UP_CYCLES} cycles"
    # dlclose really unloads the object (a thread-local destructor or a leaked thread would pin it).
    assert not mapped(library)


THREADS = 8
RUN = grid(0.0, 1.0, 1e-3)
RECORDED = ["fuselage.roll", "legR.tipDeflection", "control.torque", "energy.total"]


def run_instance(fmu: Fmu, k: int, barrier: threading.Barrier | None = None) -> np.ndarray:
    # Each instance has its own start (roll, gain) so that a mix-up of instances shows. Both gear FMUs
    # have these names; in FlexGearLanding J·λ + K_D stays below the 10 N·m·s/rad of its description.
    start = {"init.roll": 0.01 * k, "controller.kd": 4.0 + 0.5 * k}
    with fmu.instance(start, instance_name=f"gear{k}") as inst:
        if barrier is not None:
            barrier.wait(timeout=60)
        rows = inst.run(RUN, RECORDED)
        assert inst.log.errors() == []
        return rows


def test_eight_threads_equal_a_serial_run(gear_fmu):
    serial = [run_instance(gear_fmu, k) for k in range(THREADS)]
    assert len({rows[-1, 1] for rows in serial}) == THREADS  # the instances really differ
    results: dict[int, np.ndarray] = {}
    failures: list[BaseException] = []
    barrier = threading.Barrier(THREADS)

    def worker(k: int):
        try:
            results[k] = run_instance(gear_fmu, k, barrier)
        except BaseException as e:  # reported below, with the thread's number
            failures.append(e)

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    assert not any(t.is_alive() for t in threads), "a stepping thread hung"
    assert failures == []
    for k in range(THREADS):
        assert np.array_equal(results[k], serial[k]), f"instance {k} differs from its serial run"
