"""Every tunable constant of the benchmark, in one documented place.

Values marked "spec" come from ``shared/spec/benchmark.md``; the others are this project's decisions
(see ``docs/decisions.md``). Code imports these names instead of writing literals.
"""

from __future__ import annotations

from pathlib import Path

# --- numerics ----------------------------------------------------------------------------------------
#: numpy's CPU features the project turns off (``NPY_DISABLE_CPU_FEATURES``) when it is imported before
#: numpy: numpy's AVX-512 loops of ``exp``, ``log``, ``sin``, ``cos``, ``arctan2``... differ from the C
#: library's (numba's) in the last bit, so on an AVX-512 machine the compiled kernels stopped matching
#: their numpy references and the recorded traces stopped repeating (docs/benchmarks.md, "Session 12:
#: numpy's AVX-512 loops"). Without them numpy takes the C library's values on every x86 machine, the
#: same as numba's; the names are numpy 2.4's groups, and the older releases' (``hylear_sumo/numerics.py``).
NUMPY_DISABLED_CPU_FEATURES = ("X86_V4", "AVX512_ICL", "AVX512_SPR")
NUMPY_DISABLED_CPU_FEATURES_BEFORE_2_4 = (
    "AVX512F", "AVX512CD", "AVX512_KNL", "AVX512_KNM", "AVX512_SKX", "AVX512_CLX", "AVX512_CNL", "AVX512_ICL",
    "AVX512_SPR",
)  # fmt: skip

# --- files -------------------------------------------------------------------------------------------
PACKAGE_DIR = Path(__file__).resolve().parent
#: Networks and routes are installed with the package's data, or found beside a source checkout.
_DATA_ROOT_CANDIDATES = (PACKAGE_DIR / "data", PACKAGE_DIR.parent)


def data_root() -> Path:
    """Folder that holds ``networks/`` and ``routes/`` (a source checkout or the installed data)."""
    for root in _DATA_ROOT_CANDIDATES:
        if (root / "networks").is_dir() and (root / "routes").is_dir():
            return root
    raise FileNotFoundError("cannot find the networks/ and routes/ folders of hylear-sumo")


#: The networks under networks/: the CTS layouts and the live town (``networks build`` / ``check`` cover all).
LAYOUTS = ("straight", "tjunction", "town")
VTYPES_FILE = "vtypes.add.xml"
#: The packaged weights of the M2P3 pedestrian predictor (``planning/m2p3.py``); named here so that
#: ``train predictor`` can refuse to overwrite them before it imports the predictor's libraries.
M2P3_WEIGHTS = PACKAGE_DIR / "planning" / "weights" / "m2p3.pt"

# --- world (spec section 1) -----------------------------------------------------------------------------
STEP_LENGTH = 0.05  # s, 20 Hz
LANE_WIDTH = 4.0  # m, driving lanes
SIDEWALK_WIDTH = 4.0  # m
SPEED_LIMIT = 13.89  # m/s, 50 km/h
#: Resolution of the drivable-area raster used by the road-departure check (m per cell).
ROADMAP_RESOLUTION = 0.1
#: Raster margin around the network's bounding box (m).
ROADMAP_MARGIN = 2.0

# --- ego (spec section 2) -------------------------------------------------------------------------------
EGO_LENGTH = 4.18  # m
EGO_WIDTH = 1.80  # m
WHEELBASE = 2.5  # m, centred in the footprint
MAX_STEER = 0.6108652381980153  # rad, 35 degrees
#: The accelerations of the speed actions (hylear_sumo.actions: accelerate 0, maintain 1, brake 2).
ACCELERATE_ACCEL = 2.5  # m/s^2
MAINTAIN_ACCEL = 0.0  # m/s^2
BRAKE_ACCEL = -5.0  # m/s^2
ACTION_ACCELERATIONS = (ACCELERATE_ACCEL, MAINTAIN_ACCEL, BRAKE_ACCEL)
#: Pure-pursuit look-ahead: max(MIN, GAIN * speed) metres ahead of the rear axle.
PURSUIT_LOOKAHEAD_MIN = 4.0
PURSUIT_LOOKAHEAD_GAIN = 0.6
#: Driver's eye relative to the footprint centre (forward, to the left), for line of sight.
DRIVER_FORWARD = 0.3
DRIVER_LEFT = 0.4

# --- actors (spec section 3) ----------------------------------------------------------------------------
CAR_LENGTH = 4.18
CAR_WIDTH = 1.80
PEDESTRIAN_RADIUS = 0.25  # m, the crash disc
#: Points on the pedestrian's disc tested for line of sight (the centre plus this many on the rim).
VISIBILITY_RIM_POINTS = 8
VISIBILITY_RANGE = 50.0  # m
#: The yielding car of scenario 10: its cruise speed, the gap it keeps to a pedestrian ahead of it,
#: the half-width of the corridor in which a pedestrian counts as in front of it, its comfortable
#: deceleration and acceleration.
YIELD_CAR_SPEED = 9.0
YIELD_GAP = 3.0
YIELD_CORRIDOR = 2.5
YIELD_DECEL = 4.0
YIELD_ACCEL = 2.0
#: The wrong-way car of scenario 11 stops with this bumper-to-bumper gap to the ego, braking at most
#: this hard.
WRONG_WAY_STOP_GAP = 10.0
WRONG_WAY_DECEL = 5.0
#: Speed bands (m/s): scenario 10 keeps 20-50 km/h, 11 and 12 at most 20 km/h.
KMH = 1.0 / 3.6
BAND_10 = (20.0 * KMH, 50.0 * KMH)
BAND_11_12 = (0.0, 20.0 * KMH)

#: The scripted pedestrians of the CTS scenarios are SUMO persons of type "walker", placed every step by
#: ``person.moveToXY`` (sumo-gui and FCD output show walkers); False restores the small vehicles of type
#: "pedestrian" that stood in for them while SUMO 1.28 was believed to crash there (docs/decisions.md).
CTS_PEDESTRIANS_AS_PERSONS = True

# --- episodes (spec section 5) ---------------------------------------------------------------------------
MAX_STEPS = 500
GOAL_TOLERANCE = 3.0  # m
#: The largest seed anywhere (the command line, the env, the store): SUMO's ``--seed`` is a signed 32-bit
#: integer, and seeds also seed numpy generators, which take none below 0.
SEED_MAX = 2**31 - 1
#: The scene splits (spec section 4): train, validation, test, and the quick split of the benchmark runs.
SPLITS = ("train", "validation", "test", "quick")

# --- the results store and the executors (docs/results-store.md, docs/cluster.md) ------------------------
#: How long a writer of the results store waits for another writer's lock before it gives up (s).
STORE_BUSY_TIMEOUT_S = 60.0
#: How long ``bench`` / ``train --executor ray --address X`` tries to reach the cluster before it gives
#: up (s): a TCP connection to the address first, then Ray's own start-up, each within this time.
RAY_CONNECT_TIMEOUT_S = 10.0
#: CPUs each Ray actor reserves (a batch worker, a trainer's collector): an episode is single-threaded.
RAY_WORKER_CPUS = 1
#: A batch episode's default wall-clock limit (``bench --timeout``): its worker is killed and replaced
#: after this long and the episode stored as an error (s; 0 on the command line = none).
EPISODE_TIMEOUT_S = 600.0
#: How long a worker process may take to start (Python, the package's imports, its state) before the
#: job it was given counts as failed (s). A job's own time limit (``bench --timeout``) runs from the
#: moment its worker starts it, so a slow start on a loaded machine does not eat into an episode's time.
WORKER_START_TIMEOUT_S = 300.0

# --- safety and metrics (spec section 6) ----------------------------------------------------------------
NEAR_MISS_FRONT = 1.5  # m the footprint grows to the front
NEAR_MISS_SIDE = 0.5  # m to the back and the sides
NEAR_MISS_MIN_SPEED = 0.1  # m/s
JERK_COMFORT_BOUND = 4.13  # m/s^3, nuPlan's longitudinal-jerk bound
#: Contacts between two samples (``sim.safety.swept_crash``): where footprints come within what they
#: can move in a step, the step is sub-sampled so that no point of either moves more than this (m).
SWEEP_RESOLUTION = 0.02
#: Metres added to the reach of the distance pre-filters that skip the exact footprint, sweep and
#: line-of-sight checks where nothing can be near: any positive value gives the same results (it only
#: absorbs rounding between the pre-filter's and the check's arithmetic).
CHECK_PREFILTER_MARGIN = 0.01
#: Arrays of at most this many entries (the few pedestrians of a CTS scene) take the plain-Python loop of
#: the per-step geometry checks (same operations, same order, same bits): numpy's per-call overhead
#: (about a microsecond a call) would be most of their cost; longer arrays (live mode's crowds) stay in numpy.
SCALAR_PATH_MAX = 4
#: Relative band around a squared radius within which a plain-Python distance test (``d^2`` against
#: ``r^2``) defers to ``np.hypot``: outside it no rounding of either can change the answer, so the test
#: gives ``np.hypot(dx, dy) <= r``'s result without numpy's call overhead.
SQUARED_DISTANCE_BAND = 1e-9
RISK_ACCEPTABLE = 0.1
SI_CRASH_LIMIT = 5.0  # % per scenario
SI_NEAR_MISS_LIMIT = 10.0  # %
#: The SI's interval (``reporting.table.si_bootstrap``, docs/results-store.md): resamples of each scenario's
#: scenes (with replacement, within the scenario), the generator's seed (with the row's label: the same rows
#: give the same interval whatever else is in the table) and the interval's level (percentiles).
SI_BOOTSTRAP_RESAMPLES = 4000
SI_BOOTSTRAP_SEED = 20231
SI_BOOTSTRAP_LEVEL = 0.95
#: Crash heat maps (``reporting.figures``, docs/results.md "The notebook"): scenes aimed at per cell (the
#: cells follow the scene grid's values, so that every cell holds the same share of it), the bounds on the
#: bins per axis, at most this many cells with crashes/scenes written in every cell (beyond it only the cells
#: with crashes), and the car-speed bins of 11 and 12 (km/h).
HEATMAP_SCENES_PER_CELL = 6
HEATMAP_MIN_BINS = 3
HEATMAP_MAX_BINS = 16
HEATMAP_ANNOTATE_CELLS = 60
HEATMAP_CAR_SPEED_BIN = 2.0

# --- reference agents -------------------------------------------------------------------------------------
TTC_HORIZON = 3.0  # s, the ttc agent brakes for a predicted meeting within this time
#: The test-time safety shield of the learned methods (``hylear:shield=ttc``, beyond the paper): it brakes
#: in place of the policy's accelerate or maintain when a visible road user's constant-velocity path meets
#: the ego's within this time (s), as the ttc agent would; off by default.
SHIELD_TTC_HORIZON = 3.0
#: Simulation steps between a NavSAC policy's decisions at test time and in its training's validation
#: (``NavSACConfig.act_period``; training's transitions keep ``decision_period``): 1 = decide every 0.05 s
#: step. The shipped HyLEAR's weights (trained at period 5) crashed in 5.6 % of the 108 validation
#: episodes deciding every step against 9.3 % deciding every 5th (issue 21; docs/learning.md).
POLICY_ACT_PERIOD = 1
#: Ego speed (m/s) below which a NavSAC transition counts as a standstill for the recovery-heavy batch
#: (``NavSACConfig.recovery_fraction``): the states where a policy that stopped must decide to go again
#: (issue 21, item 5: NavSAC-p stood for ever in 09, 11 and 12).
RECOVERY_SPEED = 0.5
#: Extra metres an agent keeps before a blocked plan's hold point when it decides to brake for it.
HOLD_MARGIN = 0.2
#: Discs that cover a car's footprint in time-to-collision checks (count along its length).
CAR_COVER_DISCS = 3

# --- live mode: SUMO drives the world (docs/live.md) -----------------------------------------------------
#: The shipped live scenario: the town of networks/town with the demand of routes/town.rou.xml.
LIVE_TOWN_CONFIG = "town.sumocfg"  # in routes/
LIVE_TOWN_EGO = "ego"  # the vehicle of the town's demand that the project takes over
#: Radius (m) of the context subscriptions around the ego through which SUMO hands back the vehicles and
#: persons near it each step: the visibility range plus a car's length and a margin, so that every
#: road user the checks and the agents can see is read, and the cost does not grow with the city.
LIVE_SUBSCRIPTION_RADIUS = 60.0
#: Radius (m) within which SUMO maps the ego onto a lane when the session moves it (``moveToXY``'s
#: matchThreshold): a quarter of the cost of SUMO's 100 m default in a city; beyond it the session
#: asks again with the default.
LIVE_MATCH_THRESHOLD = 20.0
#: Step limit of a live episode (120 s at 20 Hz): user routes are longer than the CTS ones.
LIVE_MAX_STEPS = 2400
#: How long (simulated s) a live reset waits for the ego to depart before it gives up.
LIVE_MAX_WAIT_S = 3600.0
#: How long (simulated s) after its departure SUMO may drive the ego until its footprint is wholly on road
#: cells (a vehicle inserted at departPos="0" has its back hanging off its first lane's start); the
#: project takes it over from then on, and a reset that waits longer gives up with one line.
LIVE_TAKEOVER_WAIT_S = 10.0
#: Margin (m) around the ego's route's bounding box inside which the road raster is built: the raster
#: of a whole city at 0.1 m would cost more than the episode.
LIVE_RASTER_MARGIN = 70.0
#: SUMO's drivers decide (car following, lane changes) every this many seconds while they move every
#: 0.05 s step: at the ego's 20 Hz a decision per step costs SUMO four times as much for cars (perf live,
#: docs/live.md); vehicle types that set their own actionStepLength keep it.
LIVE_ACTION_STEP_LENGTH = 0.5
#: Extra SUMO options of every live run (the step length is the ego model's, set beside them): SUMO's
#: collision report is kept as a cross-check (the footprint checks decide) but without its junction
#: checks (a fifth of SUMO's step with 1,000 road users), collisions only warn (SUMO would teleport the
#: colliders), teleports after SUMO's default jam time.
LIVE_SUMO_OPTIONS = (
    "--no-step-log",
    "true",
    "--collision.action",
    "warn",
    "--default.action-step-length",
    str(LIVE_ACTION_STEP_LENGTH),
)
#: The live bench: episodes of the shipped town, seeds 0 .. N-1 by default.
LIVE_BENCH_EPISODES = 10
#: perf live: the number of SUMO-driven actors of each measurement, the town's size (junctions per side,
#: block length, m) that holds them, and the steps of each measurement (the ego crosses the 700 m town
#: in about 1,035 steps).
LIVE_PERF_ACTORS = (10, 100, 1000)
LIVE_PERF_GRID = 8
LIVE_PERF_BLOCK = 100.0
LIVE_PERF_STEPS = 1000
#: Share of persons among the actors of perf live (the others are cars).
LIVE_PERF_PERSON_SHARE = 0.6

# --- the layered observation (hylear_sumo/observation/layers.py) -------------------------------------------
#: uint8 levels per m/s of a pedestrian's velocity component in the ``ped_forward`` / ``ped_left``
#: channels, around LAYER_ZERO_VELOCITY (0 m/s): 40 resolves 0.025 m/s and spans +-3.2 m/s, beyond the
#: fastest walker of any split (2.85 m/s).
LAYER_VELOCITY_SCALE = 40.0
LAYER_ZERO_VELOCITY = 128
#: ``ground`` channel levels of off-road, road and sidewalk cells, and the ``route`` channel's level
#: of the planned path; ``vehicles`` holds other vehicles at FULL and the ego's footprint at EGO.
LAYER_GROUND_LEVELS = (0, 128, 255)
LAYER_FULL = 255
LAYER_EGO = 128

# --- the observation encoder (hylear_sumo/observation/encoder.py) -------------------------------------------
#: The observation's ground crop reads each pixel's road-raster class from a table of blocks of
#: 2**GROUND_BLOCK_SHIFT cells a side that hold one class (observation/draw_kernel.py), and the raster
#: itself only in blocks where classes differ: 2 (0.4 m blocks of the 0.1 m cells) leaves no such block in
#: the shipped layouts (their edges lie on a 0.4 m grid), and a frame touches 1/16 of the memory it would
#: in the raster (the T-junction's is 5.5 MB). Any value gives the same images.
GROUND_BLOCK_SHIFT = 2
#: Rows a pedestrian's position history holds before it doubles (one row per step it is visible; a
#: benchmark episode has at most MAX_STEPS + 1 observations, so one buffer of this size rarely grows).
PED_HISTORY_ROWS = 128

# --- Learning (the learners' own hyperparameters are their config dataclasses in hylear_sumo/learning/)
#: The weight of HyLEAR's imitation loss toward IS-DESPOT's action that ``train hylear`` uses unless
#: ``--imitation`` says otherwise: the annealed mix with this term won the measured comparison of the
#: three mixes (docs/learning.md, "Which mix").
HYLEAR_IMITATION_WEIGHT = 0.2
#: Learners fed by collectors (HyLEAR's, and NavSAC-p's with ``--collectors N``;
#: ``training/collectors.py``): learner updates between two publications of the policy's weights to
#: the collectors (the default of ``HyLEARConfig.sync_every_updates``; NavSAC-p's collectors use it as
#: it is). Each sync copies the acting network (0.7 MB) to every collector before its next episode.
COLLECTOR_SYNC_EVERY_UPDATES = 250
#: Owed updates above which such a learner takes no new episode (the collectors wait for it), so that
#: the ratio of updates to decisions holds where the learner is the slower side (the default of
#: ``HyLEARConfig.max_update_backlog``; NavSAC-p's collectors use it as it is).
COLLECTOR_MAX_UPDATE_BACKLOG = 400
#: Most updates such a learner runs before it looks for a collected episode again: a few at a time, so
#: episodes keep flowing in while it pays off its debt.
COLLECTOR_UPDATES_PER_LOOK = 8
#: The upper ends of the hyperparameters that size memory or processes (every trainer's ranges,
#: hylear_sumo/learning/hyperparameters.py): no value a run can ask for allocates without limit.
#: Replay or training-data capacity in decisions: 10x NavSAC's default, about 14 GB of 48 x 48 images.
MAX_REPLAY_DECISIONS = 1_000_000
#: Units of one layer (trunk, heads, LSTM): 16x the widest default.
MAX_LAYER_WIDTH = 4096
#: Transitions (or whole episodes) in one update batch.
MAX_BATCH = 4096
#: Observation image side in pixels (the learners use 48; 256 x 256 x 3 bytes is 192 kB a frame).
MAX_IMAGE_PX = 256
#: Collector processes of a trainer, and torch threads of a learner.
MAX_COLLECTORS = 64
MAX_TORCH_THREADS = 64
#: Counts that size no memory (steps, updates, episodes, a schedule's length): about a decade of training.
MAX_TRAINING_COUNT = 10**12
#: HyLEAP's node head in a search: batches of at most this many rows run the compiled head
#: (``kernels.head_forward``, no torch call), larger ones torch's ``addmm``. Both give the same bits
#: (tests/test_kernels.py checks the compiled head against torch up to past this limit), so this sets
#: only the speed and the largest search (3 K rows a batch) whose learned bounds run compiled in the
#: trial loop: since the head's vector blocks (docs/benchmarks.md "fifth pass") the compiled head is
#: about twice as fast as torch's on one thread at 64 to 2,000 rows (process time, best of 7: 448 rows
#: 75 against 158 µs, 1,000 rows 167 / 324), so the limit is no longer a crossover but the batch size
#: checked against torch (tests at 1,024 and 2,000 rows).
HEAD_COMPILED_MAX_ROWS = 1024
