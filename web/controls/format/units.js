/** Degrees in the interface, radians everywhere else (the core's API): the conversion lives here only. */

/** @param {number} degrees @returns {number} radians */
export const degToRad = (degrees) => (degrees * Math.PI) / 180;

/** @param {number} radians @returns {number} degrees */
export const radToDeg = (radians) => (radians * 180) / Math.PI;
