"""The centre-of-mass energies of one trial read from a C3D file.

    PYTHONPATH=build/python python3 examples/c3d_energies.py TRIAL.c3d DOG.yaml energies.png

Reads the file (force plates and markers), runs every stage in memory and plots Ep, Ek and
Em = Ep + Ek over the analysed stride (/energetics/series on /com's time base). Prints the
trial's energy recovery (Eq. 8) and limb phase.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import quadwalk  # noqa: E402


def main(c3d: str, dog: str, png: str) -> None:
    trial = quadwalk.read_trial(c3d)
    for w in trial.warnings:
        print("warning:", w, file=sys.stderr)
    result = quadwalk.process(trial, dog)
    e = result.series("energetics")  # t_s, Ep_J, Ek_J, Em_J, P_com_W
    fig, ax = plt.subplots(figsize=(6, 4))
    for col, label in (("Ep_J", "potential Ep"), ("Ek_J", "kinetic Ek"), ("Em_J", "Ep + Ek")):
        ax.plot(e["t_s"], e[col] - e[col].mean(), label=label)
    ax.set_xlabel("time from hind contact H1 (s)")
    ax.set_ylabel("energy about its mean (J)")
    ax.set_title(f"{trial.name}: ER {result.summary['ER']:.2f}, phase {result.summary['phase_pct']:.0f} %")
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(f"ER {result.summary['ER']:.6g} phase_pct {result.summary['phase_pct']:.6g}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], sys.argv[3])
