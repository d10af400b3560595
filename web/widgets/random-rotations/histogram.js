/** the histogram's bins over [0, π] */
export const BINS = 12;

/** the share of uniform rotations whose angle is below θ: ∫₀^θ (1 − cos t)/π dt = (θ − sin θ)/π */
const share = (theta) => (theta - Math.sin(theta)) / Math.PI;

/**
 * The angle test of a draw of rotations: a rotation drawn uniformly (Haar measure) has its angle θ ∈ [0, π] with
 * density (1 − cos θ)/π (small angles are rare: few rotations are near the identity, as few points of a ball are
 * near its centre). The angles are binned, each bin's count compared with what that density expects, and the gap
 * summed as Pearson's χ² (about BINS − 1 for a uniform draw).
 * @param {Float64Array | number[]} angles θ of each rotation, radians in [0, π] (from the core)
 * @returns {{ observed: number[], expected: number[], chi: number, width: number, belowSixty: number,
 *   belowSixtyExpected: number, expectedDensity: (theta: number) => number }}
 */
export function angleHistogram(angles) {
  const n = angles.length;
  const width = Math.PI / BINS;
  const observed = new Array(BINS).fill(0);
  let belowSixty = 0;
  for (const theta of angles) {
    observed[Math.min(BINS - 1, Math.floor(theta / width))]++;
    if (theta < Math.PI / 3) belowSixty++;
  }
  const expected = observed.map((_, b) => n * (share((b + 1) * width) - share(b * width)));
  const chi = observed.reduce((sum, c, b) => sum + (c - expected[b]) ** 2 / expected[b], 0);
  return {
    observed,
    expected,
    chi,
    width,
    belowSixty: belowSixty / n,
    belowSixtyExpected: share(Math.PI / 3),
    expectedDensity: (theta) => (1 - Math.cos(theta)) / Math.PI,
  };
}
