import { bilingual } from '../prop-types.js';

export const props = {
  type: 'object',
  description:
    'an arm of a few thousand vertices held by two bones (`core.skinning`), drawn twice side by side: linear blend skinning (LBS) and dual-quaternion blending (DLB), each deformed by the core on every change; the student twists the forearm about its own axis and bends the joint; the area of the joint’s cross-section of each arm against its rest area, LBS’s falling to nothing at a half-turn twist (the candy wrapper) while DLB’s stays; asks first what LBS does to the wrist at a half-turn twist',
  additionalProperties: false,
  properties: {
    /** the forearm's twist about its own axis (x), degrees */
    twistDeg: { type: 'number', minimum: -180, maximum: 180, default: 90 },
    /** the bend of the joint about z, degrees */
    bendDeg: { type: 'number', minimum: -135, maximum: 135, default: 30 },
    /** rings along the arm (times 48 vertices a ring; an odd number puts a ring exactly at the elbow) */
    rings: { type: 'integer', minimum: 9, maximum: 201, default: 65 },
    /** whether the cross-sections wait for the student's guess */
    predict: { type: 'boolean', default: true },
    /** the step's goal in one sentence, when the widget is the whole of its step (none by default) */
    goal: { ...bilingual, default: null },
  },
};

/** Saved: { twistDeg, bendDeg, done } (done: the goal reached). */
export const saved = ['twistDeg', 'bendDeg'];
