"""Documented limits on what romap reads and runs, in one place.

Every reader refuses input beyond these with a one-line error naming the file (and line or key),
so that hostile or broken input cannot make romap crash, hang or take unbounded memory. See
``docs/robustness.md`` for the reasons behind each number.
"""

from __future__ import annotations

#: Seeds are integers in [0, 2**32 - 1] on every verb and in model files.
MAX_SEED = 2**32 - 1
#: Gibbs chains per labelling unit, sweeps per chain, and their product (the sampler keeps an
#: energy and a feature vector per chain and sweep, about 200 bytes: 2e6 is about 400 MB).
MAX_CHAINS = 1000
MAX_SWEEPS = 1_000_000
MAX_CHAIN_SWEEPS = 2_000_000
#: Largest coordinate magnitude (metres) in maps, logs and trajectories.
MAX_COORDINATE = 1e9
#: Largest number of beams in one laser scan (CARMEN line or ROS LaserScan message).
MAX_BEAMS = 100_000
#: Largest pose coordinate (metres) in a robot log: trajectories are resampled along the path,
#: so memory grows with the distance travelled (100 km is far beyond any building).
MAX_POSE_COORDINATE = 1e5
#: Readings beyond this range (metres) are no return, whatever the scanner's range_max says (no
#: laser measures 10 km; a range of 1e30 would put segments beyond MAX_COORDINATE).
MAX_RANGE = 1e4
#: Longest text line (characters) of a CARMEN log or a map file: a longer line is refused
#: without being held in memory whole.
MAX_LINE_CHARS = 4_000_000
#: Longest number literal (characters) in a text map; longer ones are refused, not parsed.
MAX_NUMBER_CHARS = 64
#: Largest ``exact_states`` budget (3^12 labellings: 4 MB of energies, a few seconds per unit).
MAX_EXACT_STATES = 3**12


def check_sampler_sizes(n_chains: int, n_sweeps: int, burn_in: int, *,
                        names: tuple[str, str, str] = ("chains", "sweeps", "burn-in"),
                        ) -> str | None:
    """Why these sampler sizes are refused (a phrase naming the setting by ``names``: flags or
    model-file keys), or None if fine."""
    chains, sweeps, burn = names
    if not 1 <= n_chains <= MAX_CHAINS:
        return f"{chains} must be in 1..{MAX_CHAINS}, got {n_chains}"
    if not 1 <= n_sweeps <= MAX_SWEEPS:
        return f"{sweeps} must be in 1..{MAX_SWEEPS}, got {n_sweeps}"
    if not 0 <= burn_in < n_sweeps:
        return f"{burn} must be in 0..{sweeps}-1 = {n_sweeps - 1}, got {burn_in}"
    if n_chains * n_sweeps > MAX_CHAIN_SWEEPS:
        return (f"{chains} x {sweeps} must be at most {MAX_CHAIN_SWEEPS} (memory grows with "
                f"it), got {n_chains} x {n_sweeps}")
    return None
