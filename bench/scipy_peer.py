#!/usr/bin/python3
"""What a user would pick instead of Paynter (issue 6, rows 1 and 2).

Solves the state-space model Paynter exported (x' = A x + B u + e, y = C x + D u,
u = U0 + U1 sin(w t + phi)) with SciPy's solve_ivp (LSODA, BDF, DOP853) at the same
tolerances and output times, timed inside Python with time.perf_counter around the
solve_ivp call only, and evaluates the frequency response of the same matrices with
scipy.signal.freqresp. Errors are measured against the exact solution the benchmark
computed (bench/state_space.cpp), which this script also checks independently with
scipy.linalg.expm of the augmented matrix.

Run with Debian's /usr/bin/python3 (python3-scipy), not the python3 on PATH.
"""
import argparse
import json
import warnings
import statistics
import sys
import time

import numpy as np
import scipy
from scipy import linalg, signal
from scipy.integrate import solve_ivp


def load_model(path):
    with open(path) as f:
        m = json.load(f)
    model = {
        "A": np.array(m["A"], dtype=float),
        "B": np.array(m["B"], dtype=float)[:, 0],
        "C": np.array(m["C"], dtype=float)[0],
        "D": float(np.array(m["D"], dtype=float)[0, 0]),
        "e": np.array(m["e"], dtype=float),
        "x0": np.array(m["x0"], dtype=float),
        "U0": m["input"]["U0"],
        "U1": m["input"]["U1"],
        "omega": m["input"]["omega"],
        "phase": m["input"]["phase"],
        "start": m["start"],
        "stop": m["stop"],
        "rtol": m["solver"]["relTol"],
        "atol": m["solver"]["absTol"],
        "max_step": m["solver"].get("maxStep", 0.0),
    }
    return model


def max_relative_error(y, exact):
    return float(np.max(np.abs(y - exact)) / np.max(np.abs(exact)))


def exact_check(m, times, y_exact, every):
    """y at every `every`-th time from expm of the augmented matrix of [x; 1; sin; cos]."""
    n = m["A"].shape[0]
    aug = np.zeros((n + 3, n + 3))
    aug[:n, :n] = m["A"]
    aug[:n, n] = m["B"] * m["U0"] + m["e"]
    aug[:n, n + 1] = m["B"] * m["U1"]
    aug[n + 1, n + 2] = m["omega"]
    aug[n + 2, n + 1] = -m["omega"]
    phase0 = m["omega"] * m["start"] + m["phase"]
    z0 = np.concatenate([m["x0"], [1.0, np.sin(phase0), np.cos(phase0)]])
    picked = list(range(0, len(times), every))
    y = []
    for k in picked:
        t = times[k]
        z = linalg.expm(aug * (t - m["start"])) @ z0
        y.append(m["C"] @ z[:n] + m["D"] * (m["U0"] + m["U1"] * np.sin(m["omega"] * t + m["phase"])))
    return max_relative_error(np.array(y), y_exact[picked])


def loosened(m, times, y_exact, repeats, method, time_budget, factors=(10.0, 100.0, 1000.0)):
    """The method at looser tolerances, for a comparison at equal accuracy."""
    out = []
    for factor in factors:
        looser = dict(m, rtol=m["rtol"] * factor, atol=m["atol"] * factor)
        entry = transient(looser, times, y_exact, repeats, [method], time_budget)[method]
        entry["rtol"] = looser["rtol"]
        entry["atol"] = looser["atol"]
        out.append(entry)
    return out


def transient(m, times, y_exact, repeats, methods, time_budget):
    A, B, e = m["A"], m["B"], m["e"]
    U0, U1, w, phi = m["U0"], m["U1"], m["omega"], m["phase"]

    def fun(t, x):
        return A @ x + B * (U0 + U1 * np.sin(w * t + phi)) + e

    def jac(t, x):
        return A

    u = U0 + U1 * np.sin(w * times + phi)
    results = {}
    for method in methods:
        options = {"method": method, "t_eval": times, "rtol": m["rtol"], "atol": m["atol"]}
        if method in ("BDF", "Radau", "LSODA"):
            options["jac"] = jac  # the exact Jacobian: SciPy at its best on a linear model
        if m["max_step"] > 0:
            options["max_step"] = m["max_step"]
        samples = []
        sol = None
        for _ in range(repeats):
            t0 = time.perf_counter()
            sol = solve_ivp(fun, (m["start"], m["stop"]), m["x0"], **options)
            samples.append(time.perf_counter() - t0)
            if sum(samples) > time_budget:
                break  # a very slow method is timed fewer times (the JSON says how many)
        entry = {
            "median_s": statistics.median(samples),
            "samples_s": samples,
            "repeats": len(samples),
            "success": bool(sol.success),
            "message": sol.message,
            "nfev": int(sol.nfev),
            "njev": int(sol.njev),
            "nlu": int(sol.nlu),
            "jacobian": "exact A" if "jac" in options else "none (explicit)",
        }
        if sol.success and sol.y.shape[1] == len(times):
            y = m["C"] @ sol.y + m["D"] * u
            entry["max_relative_error"] = max_relative_error(y, y_exact)
        results[method] = entry
    return results


def frequency(m, path, repeats):
    with open(path) as f:
        fr = json.load(f)
    hz = np.array(fr["hz"], dtype=float)
    w = 2.0 * np.pi * hz
    paynter = np.array(fr["re"], dtype=float) + 1j * np.array(fr["im"], dtype=float)
    reference = np.array(fr["ref_re"], dtype=float) + 1j * np.array(fr["ref_im"], dtype=float)
    system = signal.StateSpace(m["A"], m["B"][:, None], m["C"][None, :], np.array([[m["D"]]]))
    samples = []
    h = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        _, h = signal.freqresp(system, w=w)
        samples.append(time.perf_counter() - t0)
    h = np.asarray(h).reshape(-1)
    # freqresp goes through transfer-function coefficients, which a stiff model of this
    # size cannot hold in double precision; what a careful user would write instead is one
    # complex solve per frequency, timed the same way.
    A, B, C, D = m["A"], m["B"][:, None], m["C"][None, :], m["D"]
    identity = np.eye(A.shape[0])
    solve_samples = []
    direct = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        direct = np.array([(C @ np.linalg.solve(1j * wk * identity - A, B))[0, 0] + D for wk in w])
        solve_samples.append(time.perf_counter() - t0)
    low = hz <= 100.0
    relative = np.abs(h - reference) / np.abs(reference)
    return {
        "median_s": statistics.median(samples),
        "samples_s": samples,
        "repeats": len(samples),
        "points": int(len(hz)),
        "max_relative_difference_to_paynter": float(np.max(np.abs(h - paynter) / np.abs(paynter))),
        "max_relative_error_vs_reference": float(np.max(relative)),
        "max_relative_error_vs_reference_up_to_100hz": float(np.max(relative[low])) if low.any() else None,
        "numpy_solve": {
            "median_s": statistics.median(solve_samples),
            "samples_s": solve_samples,
            "repeats": len(solve_samples),
            "max_relative_error_vs_reference": float(np.max(np.abs(direct - reference) / np.abs(reference))),
        },
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", required=True, help="state-space JSON exported by paynter-bench")
    parser.add_argument("--exact", required=True, help="CSV: time, exact y (SI)")
    parser.add_argument("--frequency", help="JSON with Paynter's frequency response")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--methods", default="LSODA,BDF,DOP853")
    parser.add_argument("--time-budget", type=float, default=60.0, help="seconds per method before it stops repeating")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()

    # freqresp warns about its badly conditioned coefficients; the JSON reports the error.
    warnings.simplefilter("ignore")
    m = load_model(args.model)
    data = np.loadtxt(args.exact, delimiter=",", skiprows=1)
    times, y_exact = data[:, 0], data[:, 1]
    out = {
        "python": sys.version.split()[0],
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "rtol": m["rtol"],
        "atol": m["atol"],
        "points": int(len(times)),
        "exact_check_expm_augmented": exact_check(m, times, y_exact, max(1, len(times) // 200)),
        "transient": transient(m, times, y_exact, args.repeats, args.methods.split(","), args.time_budget),
    }
    succeeded = [(v["median_s"], k) for k, v in out["transient"].items() if v["success"]]
    if succeeded:
        fastest = min(succeeded)[1]
        out["fastest"] = fastest
        out["fastest_loosened"] = loosened(m, times, y_exact, args.repeats, fastest, args.time_budget)
    if args.frequency:
        out["frequency"] = frequency(m, args.frequency, args.repeats)
    with open(args.out, "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()
