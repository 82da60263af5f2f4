"""Watkins's Q(lambda) over one table shared by a team's field players.

The table ``q`` is a flat float64 array of ``n_states * n_actions`` values (entry
``s * n_actions + a``); every robot owns a trace array of the same shape.  One *step* is
one decision of one robot: the robot took action ``a`` in state ``s``, got reward ``r``,
is now in ``s2`` and has chosen ``a2``; :func:`watkins_update` then does (Sutton & Barto,
*Reinforcement Learning*, 1998, Fig. 7.14)::

    a* = argmax_b Q(s2, b)          (a* = a2 when a2 ties for the maximum)
    delta = r + gamma * Q(s2, a*) - Q(s, a)
    e(s, a) = 1                     (replacing; the other actions of s are cleared)
              or e(s, a) + 1        (accumulating)
    Q += alpha * delta * e          (all entries)
    e *= gamma * lambda   if a2 == a*   else   e = 0     (the cut on exploration)

Action choice (:func:`choose`): with probability epsilon a uniformly random action
(exploration), otherwise the action of highest probability, ties broken uniformly at
random.  epsilon follows the schedule ``K ** (t / tau)`` of the game time t (restarting
at every kick-off of a game).  Probabilities are the Q values of a state normalised to
sum to 1 (:func:`probabilities`), so all-equal Q (the initial table) gives 1/n = 0.2.

Random numbers come from a small xorshift64* generator whose state lives in an int64
array slot, so a compiled team can carry it in its memory.  Only numpy and numba here.
"""

from __future__ import annotations

import numpy as np
from numba import njit

N_ACTIONS = 5


# -- random numbers -------------------------------------------------------------------


@njit(cache=True)
def seed_rng(state, slot, seed):
    """Put a non-zero generator state derived from ``seed`` (splitmix64) in state[slot]."""
    z = np.uint64(seed) + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    z = z ^ (z >> np.uint64(31))
    if z == np.uint64(0):
        z = np.uint64(1)
    state[slot] = np.int64(z)


@njit(cache=True)
def next_u64(state, slot):
    x = np.uint64(state[slot])
    x ^= x >> np.uint64(12)
    x ^= x << np.uint64(25)
    x ^= x >> np.uint64(27)
    state[slot] = np.int64(x)
    return x * np.uint64(0x2545F4914F6CDD1D)


@njit(cache=True)
def uniform(state, slot):
    """A double uniform in [0, 1)."""
    return float(next_u64(state, slot) >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@njit(cache=True)
def randint(state, slot, n):
    """An integer uniform in 0 .. n-1."""
    return int(uniform(state, slot) * n)


# -- the policy -----------------------------------------------------------------------


@njit(cache=True)
def epsilon_at(k, t_s, tau_s, floor=0.0):
    """Exploration rate at game time t_s: max(K ** (t / tau), floor); 0 for K = 0 at every
    t (the formula's 0 ** 0 = 1 at kick-off would make a "greedy" K = 0 explore there)."""
    if k == 0.0:
        return 0.0
    return max(k ** (t_s / tau_s), floor)


@njit(cache=True)
def max_q(q, s, n_actions):
    base = s * n_actions
    m = q[base]
    for a in range(1, n_actions):
        if q[base + a] > m:
            m = q[base + a]
    return m


@njit(cache=True)
def greedy(q, s, n_actions, rng, slot):
    """The action of highest Q in state s, ties broken uniformly at random."""
    base = s * n_actions
    m = max_q(q, s, n_actions)
    n_best = 0
    for a in range(n_actions):
        if q[base + a] == m:
            n_best += 1
    pick = randint(rng, slot, n_best) if n_best > 1 else 0
    for a in range(n_actions):
        if q[base + a] == m:
            if pick == 0:
                return a
            pick -= 1
    return 0


@njit(cache=True)
def choose(q, s, n_actions, eps, rng, slot):
    """Epsilon-greedy choice: returns (action, exploratory) where exploratory means the
    action is not greedy (a random draw that hit a best action is not exploratory)."""
    if eps > 0.0 and uniform(rng, slot) < eps:
        a = randint(rng, slot, n_actions)
        return a, q[s * n_actions + a] != max_q(q, s, n_actions)
    return greedy(q, s, n_actions, rng, slot), False


# -- learning -------------------------------------------------------------------------


@njit(cache=True, inline="always")
def _mark(e, s, a, replacing, n_actions):
    """Mark (s, a) in the traces: set to 1, the state's other actions cleared (replacing),
    or incremented (accumulating)."""
    if replacing:
        base = s * n_actions
        for b in range(n_actions):
            e[base + b] = 0.0
        e[base + a] = 1.0
    else:
        e[s * n_actions + a] += 1.0


@njit(cache=True, inline="always")
def _move(q, i, ei, delta, ad, alpha, visits, counted, decay):
    """Move entry i (trace ei != 0) by its step size times delta; returns its trace after
    the decay (0 below 1e-12)."""
    if counted and visits[i] * alpha < 1.0:
        q[i] += delta * ei / max(visits[i], 1.0)
    else:
        q[i] += ad * ei
    ei *= decay
    return ei if ei > 1e-12 else 0.0


@njit(cache=True, inline="always")
def _traced_step(q, e, s, a, delta, alpha, replacing, n_actions, visits, counted, decay):
    """Mark (s, a) in the traces, count its visit, move every traced entry by its step
    size times delta, then decay the traces by ``decay`` (0: clear them)."""
    _mark(e, s, a, replacing, n_actions)
    visits[s * n_actions + a] += 1.0
    ad = alpha * delta
    for i in range(q.shape[0]):
        if e[i] != 0.0:
            e[i] = _move(q, i, e[i], delta, ad, alpha, visits, counted, decay)


@njit(cache=True, inline="always")
def _listed_step(q, e, active, s, a, delta, alpha, replacing, n_actions, visits, counted,
                 decay):
    """:func:`_traced_step` over the traces listed in ``active`` (int64[1 + len(e)]: the
    count, then the indices; every non-zero trace listed once): the same entries change by
    the same amounts, as each entry's update reads only itself.  (s, a) joins the list if
    it was not traced; entries that reach 0 leave it."""
    i = s * n_actions + a
    if e[i] == 0.0:
        active[0] += 1
        active[active[0]] = i
    _mark(e, s, a, replacing, n_actions)  # cleared entries stay listed until the pass
    visits[i] += 1.0
    ad = alpha * delta
    m = 0
    for j in range(1, active[0] + 1):
        i = active[j]
        if e[i] != 0.0:
            e[i] = _move(q, i, e[i], delta, ad, alpha, visits, counted, decay)
            if e[i] != 0.0:
                m += 1
                active[m] = i
    active[0] = m


@njit(cache=True)
def clear_listed(e, active):
    """Zero every listed trace and empty the list."""
    for j in range(1, active[0] + 1):
        e[active[j]] = 0.0
    active[0] = 0


@njit(cache=True, inline="always")
def _watkins_delta(q, s, a, r, s2, a2, gamma, lam, n_actions, gap, sarsa=False):
    """(delta, trace decay) of a Watkins step (see :func:`watkins_update`); with ``sarsa``
    of a SARSA(lambda) step: the next action's value, traces never cut."""
    if sarsa:
        return r + gamma * q[s2 * n_actions + a2] - q[s * n_actions + a], gamma * lam
    best = max_q(q, s2, n_actions)
    # a* = a2 when a2 ties for the best, so Q(s2, a*) = best either way
    greedy_next = q[s2 * n_actions + a2] == best
    delta = r + gamma * best - q[s * n_actions + a]
    if gap != 0.0:
        delta -= gap * (max_q(q, s, n_actions) - q[s * n_actions + a])
    return delta, (gamma * lam if greedy_next else 0.0)


@njit(cache=True)
def watkins_update(q, e, s, a, r, s2, a2, alpha, gamma, lam, replacing, n_actions,
                   visits, counted, gap, negative_step=1.0, sarsa=False):
    """One Watkins Q(lambda) step (see the module docstring). Returns delta.

    visits float64[like q]: how often each entry was updated as the current (s, a); it is
    incremented here.  With ``counted``, entry i moves by ``max(alpha, 1 / visits[i])``
    instead of alpha: a sample average until 1/alpha visits, so a rarely tried action's
    value is not held at its initial value (the lock-in of a constant small alpha).

    ``gap`` (kappa, 0 for Watkins's rule) is advantage learning's action-gap term (Baird
    1999; Bellemare et al. 2016): delta -= kappa * (max_b Q(s, b) - Q(s, a)), which
    widens the gap between the best action and the others so that greedy choice is not
    decided by noise where one short action changes little.

    ``negative_step`` (beta, 1 for Watkins's rule) is hysteretic Q-learning's (Matignon et
    al. 2007): a negative delta moves the entries by beta times their step, so that an
    action is not blamed in full for what teammates' exploration did to its outcome.

    ``sarsa``: the on-policy rule instead (Rummery and Niranjan 1994): delta bootstraps on
    Q(s2, a2) and exploration does not cut the traces."""
    delta, decay = _watkins_delta(q, s, a, r, s2, a2, gamma, lam, n_actions, gap, sarsa)
    step = delta * negative_step if delta < 0.0 else delta
    _traced_step(q, e, s, a, step, alpha, replacing, n_actions, visits, counted, decay)
    return delta


@njit(cache=True)
def watkins_update_listed(q, e, active, s, a, r, s2, a2, alpha, gamma, lam, replacing,
                          n_actions, visits, counted, gap, negative_step=1.0,
                          sarsa=False):
    """:func:`watkins_update`, bit for bit, visiting only the traces listed in ``active``
    (int64[1 + len(e)], kept by these ``*_listed`` functions: start it at count 0 with
    zero traces).  A few dozen traces are live at a time, of a table's thousands."""
    delta, decay = _watkins_delta(q, s, a, r, s2, a2, gamma, lam, n_actions, gap, sarsa)
    step = delta * negative_step if delta < 0.0 else delta
    _listed_step(q, e, active, s, a, step, alpha, replacing, n_actions, visits, counted,
                 decay)
    return delta


@njit(cache=True)
def watkins_terminal(q, e, s, a, r, alpha, replacing, n_actions, visits, counted):
    """The last step of an episode: (s, a) earned r and nothing follows (no bootstrap).
    delta = r - Q(s, a); the traces carry it back, then are cleared.  Returns delta."""
    delta = r - q[s * n_actions + a]
    _traced_step(q, e, s, a, delta, alpha, replacing, n_actions, visits, counted, 0.0)
    return delta


@njit(cache=True)
def watkins_terminal_listed(q, e, active, s, a, r, alpha, replacing, n_actions, visits,
                            counted):
    """:func:`watkins_terminal` over the listed traces (see :func:`watkins_update_listed`);
    the list is empty after it."""
    delta = r - q[s * n_actions + a]
    _listed_step(q, e, active, s, a, delta, alpha, replacing, n_actions, visits, counted,
                 0.0)
    return delta


@njit(cache=True)
def normalise_row(q, s, n_actions, eps, out):
    """out[0:n] = (Q(s,.) - min + eps) / sum(...): the probabilities of state s."""
    base = s * n_actions
    m = q[base]
    for a in range(1, n_actions):
        m = min(m, q[base + a])
    tot = 0.0
    for a in range(n_actions):
        out[a] = q[base + a] - m + eps
        tot += out[a]
    for a in range(n_actions):
        out[a] /= tot


def probabilities(q: np.ndarray, eps: float = 0.01) -> np.ndarray:
    """Probabilities of a table q[n_states, n_actions] (vectorised normalise_row)."""
    q = np.asarray(q, dtype=np.float64)
    p = q - q.min(axis=-1, keepdims=True) + eps
    return p / p.sum(axis=-1, keepdims=True)
