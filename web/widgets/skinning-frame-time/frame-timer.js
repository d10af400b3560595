/** The frame budget at 60 frames per second, milliseconds. */
export const FRAME_MS = 1000 / 60;

/**
 * The last `size` times of one method (milliseconds), kept in a ring with no allocation per frame, and their median.
 * @param {number} size
 */
export function frameTimes(size) {
  const times = new Float64Array(size);
  const sorted = new Float64Array(size);
  let count = 0;
  let next = 0;
  return {
    add(ms) {
      times[next] = ms;
      next = (next + 1) % size;
      count = Math.min(size, count + 1);
    },
    clear() {
      count = 0;
      next = 0;
    },
    get count() {
      return count;
    },
    /** the median of the times kept (NaN before the first) */
    median() {
      if (count === 0) return NaN;
      sorted.set(times.subarray(0, count));
      const part = sorted.subarray(0, count).sort();
      const h = count >> 1;
      return count % 2 ? part[h] : (part[h - 1] + part[h]) / 2;
    },
  };
}

/** The prediction's bracket of a number of vertices that fit in one frame. */
export function fitBracket(vertices) {
  return vertices < 1e4 ? 'below10k' : vertices < 1e5 ? 'below100k' : vertices < 1e6 ? 'below1m' : 'over1m';
}
