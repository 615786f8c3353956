// The two selections, a line-by-line port of src/select/vote.cpp: the risk-aware vote of the paper
// (Sec. IV-B-2: eq. coefficient_adjustment_functions, coefficientsFromRisks, and eq. voting_equation, vote)
// and the arena selection (arenaCoefficients, normalisedCosts, lexicographicCosts, arenaVote), with
// selectMember to dispatch by method. The floating-point operations are those of the C++ code, in the same
// order, so that the page and `arena vote` select the same trajectory; tests/data/vote_vectors.json checks
// both sides.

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

// ------------------------------------------------------------------------------------ arena selection
// This project's selection, the default (include/arena/select/vote.hpp: arenaCoefficients, normalisedCosts,
// lexicographicCosts, arenaVote), ported line by line with the C++ operations in the same order.

/** The selection rules: 'arena' (the default of arena plan) and 'paper' (the paper's rank vote). */
export const SELECTION_METHODS = ['arena', 'paper'];

/** The arena selection's gain G (kArenaRiskGain in include/arena/select/vote.hpp; vote_vectors.json holds it too). */
export const ARENA_RISK_GAIN = 8.0;

function validateBase(base) {
  for (const name of OBJECTIVE_NAMES) {
    const v = base[name];
    requireRange(Number.isFinite(v) && v >= 0, `base_coefficients.${name}`, v, 'must be finite and >= 0');
  }
}

/**
 * The arena selection's weights: with the base normalised, d = WR/2 + CR/4 + LR/4 and G = ARENA_RISK_GAIN,
 *   time ∝ k_T0 + G BR,  safety ∝ k_S0,  energy ∝ k_E0,  clearance ∝ G d,  normalised to sum 1.
 * Returns {time, safety, energy, clearance}.
 */
export function arenaCoefficients(risks, base) {
  validateRisks(risks);
  validateBase(base);
  const baseSum = base.time + base.safety + base.energy;
  requireRange(baseSum > 0, 'base_coefficients', baseSum, 'at least one coefficient must be positive');
  const demand = 0.5 * risks.wind + 0.25 * risks.communication + 0.25 * risks.localization;
  const time = base.time / baseSum + ARENA_RISK_GAIN * risks.battery;
  const safety = base.safety / baseSum;
  const energy = base.energy / baseSum;
  const clearance = ARENA_RISK_GAIN * demand;
  const total = time + safety + energy + clearance;
  return { time: time / total, safety: safety / total, energy: energy / total, clearance: clearance / total };
}

/**
 * Each value's place in the front's range, 0 for the best and 1 for the worst: (v - best) / (worst - best),
 * 0 for all when the values are equal. `largerIsBetter` for clearances. The smallest value is the first
 * smallest and the largest the last largest, as std::minmax_element picks them.
 */
export function normalisedCosts(values, largerIsBetter) {
  const out = new Array(values.length).fill(0);
  if (values.length === 0) return out;
  let lo = values[0];
  let hi = values[0];
  for (let i = 1; i < values.length; ++i) {
    if (values[i] < lo) lo = values[i];
    if (!(values[i] < hi)) hi = values[i];
  }
  const range = hi - lo;
  if (!(range > 0)) return out;
  for (let i = 0; i < values.length; ++i) out[i] = largerIsBetter ? (hi - values[i]) / range : (values[i] - lo) / range;
  return out;
}

/**
 * A lexicographic criterion as one number: primary + ε secondary, ε half the smallest gap between distinct
 * primary values (1 when they are all equal).
 */
export function lexicographicCosts(primary, secondary) {
  const sorted = [...primary].sort((a, b) => a - b);
  let gap = 2.0; // no two distinct values: the secondary alone decides (epsilon 1)
  for (let i = 1; i < sorted.length; ++i)
    if (sorted[i] > sorted[i - 1]) gap = Math.min(gap, sorted[i] - sorted[i - 1]);
  const epsilon = 0.5 * gap;
  const out = new Array(primary.length);
  for (let i = 0; i < primary.length; ++i) out[i] = primary[i] + epsilon * secondary[i];
  return out;
}

/**
 * The arena selection: score = k.time c_T + k.safety c_S + k.energy c_E + k.clearance c_C, the smallest wins
 * (ties: the smallest index). `members[i]` = {objectives: [time, safety, energy], duration_s, energy_J,
 * min_clearance_m, mean_clearance_m}. Returns {index, scores, costs: {time, safety, energy, clearance}}.
 */
export function arenaVote(members, k) {
  if (members.length === 0) throw new RangeError('pareto = empty: there is nothing to vote on');
  const duration = members.map((m) => m.duration_s);
  const safety = members.map((m) => m.objectives[1]);
  const energy = members.map((m) => m.energy_J);
  const minClearance = members.map((m) => m.min_clearance_m);
  const meanClearance = members.map((m) => m.mean_clearance_m);
  const energyCost = normalisedCosts(energy, false);
  const timeCost = lexicographicCosts(normalisedCosts(duration, false), energyCost);
  const safetyCost = normalisedCosts(safety, false);
  const clearanceCost = lexicographicCosts(normalisedCosts(minClearance, true), normalisedCosts(meanClearance, true));
  let best = 0;
  let bestScore = 0;
  const scores = new Array(members.length);
  for (let i = 0; i < members.length; ++i) {
    const score = k.time * timeCost[i] + k.safety * safetyCost[i] + k.energy * energyCost[i] + k.clearance * clearanceCost[i];
    scores[i] = score;
    if (i === 0 || score < bestScore) {
      best = i;
      bestScore = score;
    }
  }
  return { index: best, scores, costs: { time: timeCost, safety: safetyCost, energy: energyCost, clearance: clearanceCost } };
}

/** 'arena' or 'paper', or throws (the result's `selection`; a result without one was voted the paper's way). */
export function parseSelection(text) {
  if (text === undefined || text === null) return 'paper';
  if (!SELECTION_METHODS.includes(text)) throw new RangeError(`selection = ${JSON.stringify(text)}: expected "arena" or "paper"`);
  return text;
}

/** The coefficients of `method` for these risks (coefficientsFromRisks or arenaCoefficients). */
export function selectionCoefficients(method, risks, base) {
  return method === 'paper' ? coefficientsFromRisks(risks, base) : arenaCoefficients(risks, base);
}

/**
 * The selection of `method` over the front (selectMember in src/select/vote.cpp): {index, scores, coefficients}.
 * `members` as arenaVote reads them; the paper's vote ranks their objectives.
 */
export function selectMember(method, members, risks, base) {
  const coefficients = selectionCoefficients(method, risks, base);
  const v = method === 'arena' ? arenaVote(members, coefficients) : vote(members.map((m) => m.objectives), coefficients);
  return { index: v.index, scores: v.scores, coefficients };
}
