"""Benchmark: FlexGear.fmu and FlexGearLanding.fmu through fmpy against a trivial one-state FMU
(Baseline.fmu).

Baseline and FlexGear run the same number of communication steps (default: 20 s at 1 ms),
FlexGearLanding its default experiment (5 s at 1 ms: the landing and its settling), and Baseline
also over the landing's 5 s, all in interleaved repeats, in two ways:

- `simulate_fmu`: fmpy's own co-simulation loop recording one output, as a user runs it;
- `doStep loop`: a bare FMU2Slave loop, one fmi2DoStep and one fmi2GetReal a step, which is
  fmpy's per-step floor.

It prints the least disturbed (smallest) wall and CPU time of each case's repeats, as the Rust
benchmarks do (this machine is shared: medians moved by 5 % between runs), the FlexGear/Baseline
ratios (target of issue 3: simulate_fmu ratio <= 1.25), and FlexGearLanding's time per step
against Baseline's per-step floor, the doStep loop (target: within 1.5 times), twice: against
Baseline's doStep loop over the same 5 s (the same experiment: each run loads the shared object
and instantiates, about 1 ms in fmpy for either FMU), and over its 20 s, which spread those
costs over four times as many steps. The output recorded is each FMU's first (FlexGearLanding's
`fuselage.x`, read off the state); a last line gives FlexGearLanding's doStep loop reading
`footR.normalForce` instead, an output that needs an evaluation of the model. It is a benchmark:
it never fails on timing.

    .venv/bin/python tests/python/bench_fmpy.py [--repeats 5] [--stop-time 20] [--landing-stop-time 5] [--step 0.001]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from fmpy import simulate_fmu  # noqa: E402

from fmu_harness import Fmu, grid, locate_fmu  # noqa: E402

TARGET_RATIO = 1.25
#: A FlexGearLanding output that needs an evaluation of the model (the first output needs none).
EVALUATED_OUTPUT = "footR.normalForce"
LANDING_TARGET_RATIO = 1.5
MODELS = ("Baseline", "FlexGear", "FlexGearLanding")


def timed(run) -> tuple[float, float]:
    wall, cpu = time.perf_counter(), time.process_time()
    run()
    return time.perf_counter() - wall, time.process_time() - cpu


def simulate(fmu: Fmu, stop: float, step: float):
    output = fmu.outputs()[:1]
    expected_rows = int(round(stop / step)) + 1

    def run():
        result = simulate_fmu(fmu.unzipdir, stop_time=stop, output_interval=step, output=output, validate=False,
                              model_description=fmu.description)  # fmt: skip
        if len(result) != expected_rows:
            raise RuntimeError(f"{fmu.path}: simulate_fmu returned {len(result)} rows, expected {expected_rows}")

    return run


def do_step_loop(fmu: Fmu, stop: float, step: float, name: str | None = None):
    points = grid(0.0, stop, step)
    name = name or fmu.outputs()[0]

    def run():
        with fmu.instance() as inst:
            inst.run(points, [name])

    return run


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--stop-time", type=float, default=20.0)
    parser.add_argument("--landing-stop-time", type=float, default=5.0)
    parser.add_argument("--step", type=float, default=1e-3)
    args = parser.parse_args()
    if args.repeats < 1:
        parser.error(f"--repeats must be at least 1, got {args.repeats}")
    for option, value in (("--step", args.step), ("--stop-time", args.stop_time),
                          ("--landing-stop-time", args.landing_stop_time)):  # fmt: skip
        if not (math.isfinite(value) and value > 0):
            parser.error(f"{option} must be a number > 0, got {value}")
    if args.step > min(args.stop_time, args.landing_stop_time):
        parser.error(f"--step ({args.step:g} s) must not exceed the stop times "
                     f"({args.stop_time:g} s, {args.landing_stop_time:g} s)")  # fmt: skip

    fmus = {name: Fmu(locate_fmu(name)) for name in MODELS}
    #: Baseline over the landing's experiment: the floor of the landing target.
    landing_floor = f"Baseline ({args.landing_stop_time:g} s)"
    # label -> (model, stop time): each model over its experiment, and Baseline also over the
    # landing's, the floor of the landing target (the same steps, load and instantiation included).
    cases = {name: (name, args.stop_time) for name in fmus} | {
        "FlexGearLanding": ("FlexGearLanding", args.landing_stop_time),
        landing_floor: ("Baseline", args.landing_stop_time),
    }
    steps = {label: int(round(stop / args.step)) for label, (_, stop) in cases.items()}
    print(f"fmpy benchmark: communication steps of {args.step:g} s ({steps['Baseline']} for Baseline and "
          f"FlexGear, {steps['FlexGearLanding']} for FlexGearLanding and {landing_floor}), "
          f"{args.repeats} interleaved repeats")  # fmt: skip
    # (mode, label) -> (wall, cpu) seconds per communication step; CPU time is the steadier figure on
    # a machine that runs other work.
    per_step: dict[tuple[str, str], tuple[float, float]] = {}
    for mode, make in (("simulate_fmu", simulate), ("doStep loop", do_step_loop)):
        runs = {label: make(fmus[name], stop, args.step) for label, (name, stop) in cases.items()}
        samples: dict[str, list[tuple[float, float]]] = {label: [] for label in cases}
        for _ in range(args.repeats):
            for label, run in runs.items():
                samples[label].append(timed(run))
        least = {
            label: (min(w for w, _ in s), min(c for _, c in s))
            for label, s in samples.items()
        }
        for label, (wall, cpu) in least.items():
            per_step[mode, label] = (wall / steps[label], cpu / steps[label])
            print(f"  {mode:13s} {label:15s} wall {wall:7.3f} s  cpu {cpu:7.3f} s  "
                  f"({1e6 * wall / steps[label]:6.2f} µs/step)")  # fmt: skip
        wall_ratio = least["FlexGear"][0] / least["Baseline"][0]
        cpu_ratio = least["FlexGear"][1] / least["Baseline"][1]
        verdict = "within" if wall_ratio <= TARGET_RATIO else "ABOVE"
        print(f"  {mode:13s} ratio FlexGear/Baseline: wall {wall_ratio:.3f}, cpu {cpu_ratio:.3f} "
              f"({verdict} the {TARGET_RATIO} target)")  # fmt: skip
    landing_steps = steps["FlexGearLanding"]
    evaluated = do_step_loop(fmus["FlexGearLanding"], args.landing_stop_time, args.step, EVALUATED_OUTPUT)
    samples = [timed(evaluated) for _ in range(args.repeats)]
    evaluated_wall, evaluated_cpu = (min(s) / landing_steps for s in zip(*samples))
    for floor_label, what in ((landing_floor, f"the same {args.landing_stop_time:g} s"), ("Baseline", f"the {args.stop_time:g}-s floor")):
        floor_wall, floor_cpu = per_step["doStep loop", floor_label]
        print(f"  Baseline's doStep loop over {steps[floor_label]} steps ({what}): "
              f"{1e6 * floor_wall:.2f} µs wall, {1e6 * floor_cpu:.2f} µs cpu a step")  # fmt: skip
        for mode in ("simulate_fmu", "doStep loop"):
            wall, cpu = per_step[mode, "FlexGearLanding"]
            verdict = "within" if wall / floor_wall <= LANDING_TARGET_RATIO else "ABOVE"
            print(f"    FlexGearLanding {mode:12s} per step / that floor: wall {wall / floor_wall:.3f}, "
                  f"cpu {cpu / floor_cpu:.3f} ({verdict} the {LANDING_TARGET_RATIO} target)")  # fmt: skip
        print(f"    FlexGearLanding doStep loop reading {EVALUATED_OUTPUT} / that floor: "
              f"wall {evaluated_wall / floor_wall:.3f}, cpu {evaluated_cpu / floor_cpu:.3f} "
              f"({1e6 * evaluated_wall:.2f} µs a step)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
