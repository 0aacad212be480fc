"""quadwalk for Python: the same C++ stages as the ``quadwalk`` command, in memory.

Read a trial, process it with a dog's morphology, look at every stage's outputs as numpy
arrays, write the same HDF5 file the CLI writes, load a study's results as pandas
DataFrames, and run the stiff-limbed model. docs/python.md has the whole API with examples.

>>> import quadwalk
>>> r = quadwalk.process("sample_trials/dog1/trial_01", "config/dogs/dog1.yaml")
>>> r.summary["ER"], r.events.phase_pct, r.com.series["vx_mps"][:3]

Stage outputs keep the names, units and shapes of the trial file's groups
(``r.energetics.series["Ep_J"]`` is ``/energetics/series`` column ``Ep_J``).
"""

from __future__ import annotations

import csv
import io
import os
import subprocess
from collections.abc import Mapping
from typing import Any, Iterator

from . import _quadwalk

__all__ = [
    "InputError",
    "ConfigError",
    "NumericsError",
    "Trial",
    "Result",
    "StageOutput",
    "read_trial",
    "process",
    "load_trial",
    "run",
    "load_study",
    "load_series",
    "model",
    "limit",
    "sweep",
    "params",
    "STAGES",
]

#: A fault in an input file (``ValueError``); ``.file``, ``.line``, ``.column`` (1-based, 0 when
#: unknown) and ``.field`` name where. The message is the CLI's.
InputError = _quadwalk.InputError
#: A fault in the configuration (dog file, dict, keyword arguments; ``ValueError``); ``.file``,
#: ``.key`` and ``.line`` name where.
ConfigError = _quadwalk.ConfigError
#: A numerical method could not give a trustworthy answer for the trial (``RuntimeError``);
#: ``.stage`` names the stage.
NumericsError = _quadwalk.NumericsError

#: The trial stages in pipeline order (the HDF5 groups of a trial file).
STAGES: tuple[str, ...] = tuple(_quadwalk.stage_names())


class StageOutput(Mapping):
    """One stage's outputs: a read-only mapping, also readable as attributes.

    Keys are the names in the stage's HDF5 group: scalars (``float``/``int``/``str``, units in
    the name), lists and matrices (numpy arrays, rows = samples), ``series`` (a dict of equal-
    length columns). Arrays of the stage's own data are views without a copy, read-only.
    """

    def __init__(self, stage: str, fields: dict[str, Any]):
        self._stage = stage
        self._fields = fields

    def __getitem__(self, key: str) -> Any:
        return self._fields[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._fields)

    def __len__(self) -> int:
        return len(self._fields)

    def __getattr__(self, key: str) -> Any:
        try:
            return self.__dict__["_fields"][key]
        except KeyError:
            raise AttributeError(f"stage '{self.__dict__.get('_stage')}' has no output '{key}'") from None

    def __dir__(self):
        return list(self._fields) + ["keys", "items", "values"]

    def __repr__(self) -> str:
        return f"<quadwalk stage {self._stage}: {', '.join(self._fields)}>"


class Trial(StageOutput):
    """A trial as read (the load stage's output, group ``/raw`` of a trial file).

    ``force_N`` (N x 3, Fx Fy Fz, N), ``markers_m`` (samples x markers x 3, m),
    ``force_rate_hz``, ``marker_rate_hz``, ``marker_names``, ``warnings``, ... .
    """

    def __init__(self, core: Any):
        self._core = core
        super().__init__("raw", core.fields())

    @property
    def name(self) -> str:
        """The trial's name: its folder's, or the lab file's stem."""
        return self._core.name

    @property
    def path(self) -> str:
        return self._core.path

    def __repr__(self) -> str:
        return f"<quadwalk.Trial {self.name}: {self.force_N.shape[0]} force samples, " \
               f"{len(self.marker_names)} markers>"


class Result:
    """A processed trial: every stage's outputs, the summary row and the warnings.

    Each stage is an attribute (``raw``, ``filter``, ``events``, ``com``, ``energetics``,
    ``model``) holding a :class:`StageOutput`, built on first access.
    """

    def __init__(self, core: Any):
        self._core = core
        self._stages: dict[str, StageOutput] = {}

    @property
    def dog(self) -> str:
        return self._core.dog

    @property
    def trial(self) -> str:
        return self._core.trial

    @property
    def summary(self) -> dict[str, Any]:
        """The trials.csv row: exactly its columns, in order; NaN (numbers) or '' (text) when
        empty."""
        return self._core.summary

    @property
    def warnings(self) -> list[str]:
        """The readers' and stages' non-fatal findings (the CLI prints them)."""
        return self._core.warnings

    @property
    def stages(self) -> list[str]:
        return self._core.stages()

    def stage(self, name: str) -> StageOutput:
        if name not in self._stages:
            self._stages[name] = StageOutput(name, self._core.stage(name))
        return self._stages[name]

    def __getattr__(self, name: str) -> StageOutput:
        if name in STAGES:
            return self.stage(name)
        raise AttributeError(name)

    def __dir__(self):
        return list(STAGES) + ["summary", "warnings", "stages", "series", "to_hdf5", "dog", "trial"]

    def series(self, stage: str):
        """The stage's ``series`` table as a DataFrame with the time column ``t_s`` (stages
        on /com's time base, as energetics, get /com's ``t_s``)."""
        import pandas as pd

        cols = dict(self.stage(stage)["series"])
        if "t_s" not in cols:
            cols = {"t_s": self.stage("com")["series"]["t_s"], **cols}
        return pd.DataFrame(cols)

    def to_hdf5(self, path: str | os.PathLike) -> None:
        """Writes the trial file the CLI writes for this trial (``quadwalk trial -o``)."""
        self._core.to_hdf5(path)

    def __repr__(self) -> str:
        return f"<quadwalk.Result {self.dog}/{self.trial}: {self.summary['status']}>"


def read_trial(path: str | os.PathLike | list, lab_up: str = "auto") -> Trial:
    """Reads a trial: a trial folder (plain text, C3D, QTM TSV, OpenSim), one lab file
    (``.c3d``), or a list of lab files read together (a QTM 3D export with its force exports;
    a ``.trc`` with its ``.mot``). ``lab_up``: ``auto``, ``x``, ``y`` or ``z`` (the lab axis
    pointing up). Raises InputError naming the file at fault."""
    return Trial(_quadwalk.read_trial(path, lab_up))


def _dog(dog: Any) -> Any:
    if isinstance(dog, _quadwalk.Dog):
        return dog
    return _quadwalk.load_dog(dog)


def process(trial: Trial | str | os.PathLike, dog: str | os.PathLike | dict, **overrides: Any) -> Result:
    """Runs every stage on a trial, in memory.

    ``trial``: a trial folder or a :class:`Trial`. ``dog``: a dog YAML file or a dict with the
    same keys. ``overrides``: stage settings with the YAML's keys, a section as a dict
    (``filter={"cutoff_hz": 20}``) or a top-level key (``mass_bias_p=0.05``); checked and
    hashed exactly as YAML (ConfigError naming the key). Raises InputError, ConfigError or
    NumericsError with the CLI's message when the trial cannot be processed."""
    core_trial = trial._core if isinstance(trial, Trial) else trial
    return Result(_quadwalk.process(core_trial, _dog(dog), overrides))


def load_trial(path: str | os.PathLike) -> Result:
    """A trial file (OUT/<dog>/<trial>.h5) as the Result ``process`` returns."""
    return Result(_quadwalk.load_trial(path))


def _cli() -> str:
    """The `quadwalk` program run() runs: $QUADWALK_EXE, the build tree's (this package at
    build/python/quadwalk/), the one `pip install` put where the environment keeps scripts
    (the wheel's script, as its RECORD lists it: venv/bin, ~/.local/bin, ...), else PATH's."""
    exe = os.environ.get("QUADWALK_EXE")
    if exe:
        return exe
    here = os.path.dirname(os.path.abspath(__file__))
    cands = [os.path.join(here, "..", "..", "quadwalk")]
    from importlib.metadata import PackageNotFoundError, distribution

    try:
        cands += [os.path.normpath(f.locate()) for f in distribution("quadwalk").files or ()
                  if f.name == "quadwalk"]
    except PackageNotFoundError:  # not installed by pip (PYTHONPATH=build/python)
        pass
    for cand in cands:
        if os.path.isfile(cand) and os.access(cand, os.X_OK):
            return cand
    return "quadwalk"


def run(config: str | os.PathLike, out: str | os.PathLike, jobs: int = 1, force: bool = False,
        figures: bool = True) -> int:
    """The batch, ``quadwalk run CONFIG -o OUT -j JOBS``: the same program, so the same files
    (worker processes; ``$QUADWALK_EXE``, else the build tree's program, else the one pip
    installed with the package, else ``quadwalk`` on PATH). Returns the exit status (0: every
    trial ok); ConfigError for a bad configuration."""
    cmd = [_cli(), "run", os.fspath(config), "-o", os.fspath(out), "-j", str(int(jobs)), "-q"]
    if force:
        cmd.append("--force")
    if not figures:
        cmd.append("--no-figures")
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode == 2:
        raise ConfigError(p.stderr.strip().removeprefix("quadwalk: "))
    if p.returncode not in (0, 1):
        raise RuntimeError(f"quadwalk run exited with {p.returncode}: {p.stderr.strip()}")
    return p.returncode


#: trials.csv's text columns (the others hold numbers), from the stage declarations.
_TEXT_COLUMNS = frozenset(c for c, text in _quadwalk.summary_columns() if text)


def load_study(out: str | os.PathLike):
    """``OUT/summary/trials.csv`` as a DataFrame: numbers as float64 (NaN where empty), the
    text columns as str ('' where empty)."""
    import pandas as pd

    path = os.path.join(os.fspath(out), "summary", "trials.csv")
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    dtypes = {c: str for c in header if c in _TEXT_COLUMNS}
    df = pd.read_csv(path, dtype=dtypes, keep_default_na=False, na_values={
        c: [""] for c in header if c not in _TEXT_COLUMNS})
    for c in header:
        if c not in _TEXT_COLUMNS:
            df[c] = df[c].astype("float64")
    return df


def load_series(out: str | os.PathLike, stage: str):
    """Every trial's ``series`` of ``stage`` as one long DataFrame: dog, trial, t_s and the
    stage's columns (energetics gets /com's t_s, its time base). Trials without the stage
    (failed) are left out."""
    import pandas as pd

    frames = []
    root = os.fspath(out)
    for dog in sorted(os.listdir(root)):
        d = os.path.join(root, dog)
        if dog == "summary" or not os.path.isdir(d):
            continue
        for name in sorted(os.listdir(d)):
            if not name.endswith(".h5"):
                continue
            r = load_trial(os.path.join(d, name))
            if stage not in r.stages:
                continue
            s = r.series(stage)
            s.insert(0, "trial", r.trial)
            s.insert(0, "dog", r.dog)
            frames.append(s)
    if not frames:
        return pd.DataFrame(columns=["dog", "trial", "t_s"])
    return pd.concat(frames, ignore_index=True)


def model(**options: Any) -> dict[str, Any]:
    """One run of the stiff-limbed model, ``quadwalk model``: keyword arguments ``hind_m,
    fore_m, back_m, mass_kg`` (required), ``p`` (0.6), ``speed_mps, period_s, phase_pct``
    (required), ``strategy`` ('immediate' | 'after_fore' | 'after_hind'), ``steps`` (125),
    ``integrator`` ('increments' | 'cvode'), ``phase_input`` ('geometric' | 'timing').
    Returns the keys of ``quadwalk model --json`` and ``series`` (a dict of numpy arrays, the
    columns of /model/series)."""
    return _quadwalk.model(**options)


def limit(**options: Any) -> dict[str, Any]:
    """The walking limit, ``quadwalk limit``: ``hind_m, fore_m, back_m, mass_kg, p,
    theta_hind_deg, phase_pct, steps, integrator``; the keys of ``quadwalk limit --json``."""
    return _quadwalk.limit(**options)


def sweep(**options: Any):
    """Collision losses against limb phase (Fig. 5), ``quadwalk sweep``: ``panel`` ('all'),
    ``theta_hind_deg`` (24.8), ``froude`` (0.25), ``step_pct`` (1), ``steps`` (125). A
    DataFrame with sweep.csv's columns (panel, phase_pct, strategy, dE_hind_J, dE_fore_J,
    dE_step_J); its ``attrs["settings"]`` is sweep_settings.json."""
    import pandas as pd

    text, settings = _quadwalk.sweep(**options)
    df = pd.read_csv(io.StringIO(text), dtype={"panel": str, "strategy": str})
    df.attrs["settings"] = settings
    return df


def params():
    """Every setting of every stage (``quadwalk params --json``) as a DataFrame: section,
    stage, key, type, unit, default, range, doc."""
    import pandas as pd

    return pd.DataFrame(_quadwalk.params())


