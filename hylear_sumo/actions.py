"""The ego's three speed actions, defined once: the index an agent returns, an env takes and a trace
records. Their accelerations are ``config.ACTION_ACCELERATIONS``.

Plain ints rather than an ``IntEnum``: they travel through numpy arrays, traces, the results store and
JSON, all of which must see ints. A larger index is the more cautious action (brake > maintain >
accelerate), which the planners use to take the more careful of two decisions.
"""

ACCELERATE, MAINTAIN, BRAKE = 0, 1, 2
N_ACTIONS = 3
