"""foothold: learned, map-based foothold selection for walking robots.

The library's maps, terrains, terrain coefficients and descriptors, the
structured-light sensor and the elevation map, the learned slip predictors,
the foothold planners and the simulated walk, with numpy arrays in and out.
See docs/python.md for a tour.

Grid convention: cell (i, j) -- row i, column j of a 2-D array -- is centred at
x = origin[0] + j * resolution, y = origin[1] + i * resolution. Rows run along
y and columns along x; heights are metres, NaN means unknown.
"""

import json as _json

import numpy as _np

from . import _foothold
from ._foothold import (
    EXCLUSION_REASONS,
    LEG_NAMES,
    Choice,
    ElevationMap,
    InputError,
    Map,
    Samples,
    ScanResult,
    Scene,
    Selector,
    Sensor,
    SimulationError,
    SlipModel,
    StartPoseError,
    Surface,
    __version__,
    coefficients,
    descriptor_names,
    descriptors,
    learn,
    load_model,
    scan,
    scene,
    terrain,
    terrain_families,
    terrain_kinds,
)

__all__ = [
    "EXCLUSION_REASONS",
    "LEG_NAMES",
    "Choice",
    "ElevationMap",
    "InputError",
    "Map",
    "Samples",
    "ScanResult",
    "Scene",
    "Selector",
    "Sensor",
    "SimulationError",
    "SlipModel",
    "StartPoseError",
    "Surface",
    "Walk",
    "coefficients",
    "descriptor_names",
    "descriptors",
    "learn",
    "load_model",
    "scan",
    "scene",
    "shared_variance",
    "terrain",
    "terrain_families",
    "terrain_kinds",
    "walk",
]

# The types show as foothold.X, where users meet them, not as the extension's.
for _name in __all__:
    _value = globals().get(_name)
    if isinstance(_value, type):
        _value.__module__ = __name__

# Columns of the walk tables that hold flags; the rest are numbers.
_FLAG_COLUMNS = {"searched", "achievable", "ground_contact"}


def _structured(table, columns, kinds):
    """Rows of a float table as a structured array with the given field kinds."""
    dtype = [(name, kinds.get(name, _np.float64)) for name in columns]
    out = _np.empty(len(table), dtype=dtype)
    for k, name in enumerate(columns):
        column = table[:, k]
        if name == "leg":
            out[name] = _np.asarray(LEG_NAMES)[column.astype(_np.intp)]
        else:
            out[name] = column
    return out


class Walk:
    """What one simulated walk measured (foothold.walk).

    summary     the dict `foothold walk` writes to summary.json
    trajectory  structured array, one row per sample: time, x, y, z, roll,
                pitch, yaw, and per leg <leg>_x, <leg>_y, <leg>_z, <leg>_contact
                (the columns of trajectory.csv) [s, m, rad]
    stances     structured array, one row per stance: leg, start_time,
                end_time, K1..K4, Q, searched, achievable, ground_contact,
                target_x/y/z, slip_distance, sliding_distance,
                intended_motion, slip (the columns of stances.csv)
    """

    def __init__(self, raw):
        self._raw = raw
        self.summary = _json.loads(raw.summary_json)
        self._trajectory = None
        self._stances = None

    @property
    def trajectory(self):
        if self._trajectory is None:
            columns = _foothold._TRAJECTORY_COLUMNS
            kinds = {name: _np.bool_ for name in columns if name.endswith("_contact")}
            self._trajectory = _structured(self._raw.trajectory_table, columns, kinds)
        return self._trajectory

    @property
    def stances(self):
        if self._stances is None:
            columns = _foothold._STANCE_COLUMNS
            kinds = {name: _np.bool_ for name in _FLAG_COLUMNS}
            kinds["leg"] = "U8"
            self._stances = _structured(self._raw.stance_table, columns, kinds)
        return self._stances

    def write(self, directory):
        """Writes trajectory.csv, stances.csv and summary.json into `directory`
        (created if missing), as `foothold walk --out` does."""
        self._raw.write(directory)

    def __repr__(self):
        s = self.summary
        return (
            f"<foothold.Walk {s['planner']}, seed {s['seed']}: {s['end']} after "
            f"{s['sim_time_s']:.2f} s, distance {s['distance_m']:.3f} m, mean slip "
            f"{s['mean_slip']} over {s['slip_samples']} stances>"
        )


def shared_variance(values, groups):
    """The share of the variance of `values` that their groups have in common.

    values: numbers; groups: one label per value (any hashable: a step's id,
    a trial's name). Returns a dict: intraclass_correlation (ICC(1) of the
    one-way analysis of variance, the estimated fraction common to a group),
    others_correlation (of each value with the mean of its group's others),
    groups and samples (groups of one value are left out). As `foothold
    train` reports for the feet of one step; see docs/learning.md.
    """
    values = _np.asarray(values, dtype=_np.float64).ravel()
    groups = list(groups)
    if len(groups) != len(values):
        raise ValueError(f"shared_variance: {len(values)} values but {len(groups)} group labels")
    numbers = {}
    ids = [numbers.setdefault(g, len(numbers)) for g in groups]
    return _foothold._shared_variance(values.tolist(), ids)


def walk(
    terrain=None,
    *,
    kind=None,
    family=None,
    terrain_seed=1,
    planner="nominal",
    path=None,
    seed=None,
    map_source="truth",
    approach_scan=0.5,
    select_at=None,
    robot=None,
    gait=None,
    sim=None,
    start=None,
    record_trajectory=True,
):
    """Simulates the hexapod walking a path with a foothold planner (ODE), as
    `foothold walk` does, and returns a Walk.

    terrain: a Map or a height-map file (complete, no NaN); or kind: a
    generated terrain (terrain_kinds(); terrain_seed for rough and rocky); or
    family: a scene of a terrain family (terrain_families(), seed
    terrain_seed), with the scene's start and path unless given.
    planner: 'nominal', 'random', 'heuristic', 'learned' (the shipped model),
    a decision-surface or slip-model .json file, or a Surface or SlipModel.
    path: segments separated by ';': forward|back|left|right D [m],
    turn A [deg] (default "forward 0.5"). seed: of the run (None: drawn, and
    reported in the summary). map_source: 'truth' or 'sensor' (the CAS map
    the trunk's sensor builds). approach_scan: with the sensor map, the
    metres of a straight approach to the start whose frames the map starts
    with (0: nothing mapped at the start). select_at: 'end-of-swing' or 'before-swing'.
    robot, gait, sim: YAML files (default: the built-in Ragno, configs/gait.yaml,
    configs/simulation.yaml). start: (x [m], y [m], yaw [deg]).
    A fall is a result; bad input raises InputError, a diverging simulation
    SimulationError.
    """
    return Walk(
        _foothold._walk(
            terrain,
            kind,
            family,
            terrain_seed,
            planner,
            path,
            seed,
            map_source,
            approach_scan,
            select_at,
            robot,
            gait,
            sim,
            start,
            record_trajectory,
        )
    )
