// The risk-aware vote of the paper (Sec. IV-B-2), a line-by-line port of src/select/vote.cpp:
// eq. coefficient_adjustment_functions (coefficientsFromRisks) and eq. voting_equation (vote).
// The floating-point operations are those of the C++ code, in the same order, so that the page and
// `arena vote` select the same trajectory; tests/data/vote_vectors.json checks both sides.

export const RISK_NAMES = ['wind', 'communication', 'localization', 'battery'];
export const OBJECTIVE_NAMES = ['time', 'safety', 'energy'];

function requireRange(ok, field, value, reason) {
  if (!ok) throw new RangeError(`${field} = ${value}: ${reason}`);
}

/** Throws unless each risk is finite and in [0, 1]. */
export function validateRisks(risks) {
  for (const name of RISK_NAMES) {
    const v = risks[name];
    requireRange(Number.isFinite(v) && v >= 0 && v <= 1, `risks.${name}`, v, 'a risk must be in [0, 1]');
  }
}

/**
 * eq. coefficient_adjustment_functions: with s = WR/2 + CR/4 + LR/4 - BR,
 *   k_S = γ k_S0 (1 + s),  k_T = γ k_T0 (1 - s),  k_E = γ k_E0 (1 + WR/2 + BR/2),  k_S + k_T + k_E = 1.
 * `risks` = {wind, communication, localization, battery}, `base` = {time, safety, energy}.
 */
export function coefficientsFromRisks(risks, base) {
  validateRisks(risks);
  for (const name of OBJECTIVE_NAMES) {
    const v = base[name];
    requireRange(Number.isFinite(v) && v >= 0, `base_coefficients.${name}`, v, 'must be finite and >= 0');
  }
  const s = 0.5 * risks.wind + 0.25 * risks.communication + 0.25 * risks.localization - risks.battery;
  const kSafety = base.safety * (1.0 + s);
  const kTime = base.time * (1.0 - s);
  const kEnergy = base.energy * (1.0 + 0.5 * risks.wind + 0.5 * risks.battery);
  const total = kSafety + kTime + kEnergy;
  requireRange(total > 0, 'base_coefficients', total,
    'the coefficients vanish for these risks: give a positive base coefficient to another objective');
  const gamma = 1.0 / total;
  return { time: gamma * kTime, safety: gamma * kSafety, energy: gamma * kEnergy };
}

/** Rank of each value (1 = smallest; ties share the smaller rank: 1 + the number of strictly smaller values). */
export function objectiveRanks(values) {
  const ranks = new Array(values.length).fill(1);
  for (let i = 0; i < values.length; ++i)
    for (let j = 0; j < values.length; ++j)
      if (values[j] < values[i]) ++ranks[i];
  return ranks;
}

/**
 * eq. voting_equation: R_final = k_T R_T + k_S R_S + k_E R_E over the Pareto set. `objectives[i]` =
 * [time, safety, energy]. Returns {index, scores, ranks}: the smallest R_final wins, ties the smallest index.
 */
export function vote(objectives, k) {
  if (objectives.length === 0) throw new RangeError('pareto = empty: there is nothing to vote on');
  const ranks = [0, 1, 2].map((o) => objectiveRanks(objectives.map((row) => row[o])));
  let best = 0;
  let bestScore = 0;
  const scores = new Array(objectives.length);
  for (let i = 0; i < objectives.length; ++i) {
    const score = k.time * ranks[0][i] + k.safety * ranks[1][i] + k.energy * ranks[2][i];
    scores[i] = score;
    if (i === 0 || score < bestScore) {
      best = i;
      bestScore = score;
    }
  }
  return { index: best, scores, ranks };
}
