"""Fig. 4 of the paper from a study's results, with pandas and matplotlib.

    quadwalk run config/study.yaml -o out        # or quadwalk.run(...)
    PYTHONPATH=build/python python3 examples/fig4_from_study.py out fig4.png

Compression ratio CR (filled) and energy recovery ER (open) against Froude number, one colour
per dog, each with its quadratic least-squares fit c0 + c1 Fr + c2 Fr^2. The dogs left out of
Fig. 4 (docs/batch.md) are those summary/fig4_fits.csv marks as not included. Prints the fits
as JSON (dog -> quantity -> [c0, c1, c2]).
"""

import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

import quadwalk  # noqa: E402


def main(out: str, png: str) -> None:
    trials = quadwalk.load_study(out)
    ok = trials[trials["status"] == "ok"]
    fits = pd.read_csv(os.path.join(out, "summary", "fig4_fits.csv"))
    included = set(fits.loc[fits["included"].astype(str).isin(["1", "true", "True"]), "dog"])
    fig, ax_cr = plt.subplots(figsize=(6, 4))
    ax_er = ax_cr.twinx()
    result = {}
    for i, (dog, rows) in enumerate(ok.groupby("dog", sort=True)):
        if dog not in included:
            continue
        colour = f"C{i}"
        fr_line = np.linspace(rows["froude"].min(), rows["froude"].max(), 50)
        result[dog] = {}
        for q, ax, face in (("CR", ax_cr, colour), ("ER", ax_er, "none")):
            pts = rows[["froude", q]].dropna()
            ax.scatter(pts["froude"], pts[q], edgecolors=colour, facecolors=face, label=f"{dog} {q}")
            if len(pts) >= 3:
                c2, c1, c0 = np.polyfit(pts["froude"], pts[q], 2)
                result[dog][q] = [c0, c1, c2]
                ax.plot(fr_line, c0 + c1 * fr_line + c2 * fr_line**2, color=colour,
                        linestyle="-" if q == "CR" else "--")
    ax_cr.set_xlabel("Froude number")
    ax_cr.set_ylabel("compression ratio CR (filled)")
    ax_er.set_ylabel("energy recovery ER (open)")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(json.dumps(result))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
