// Lesson 6's exercises in Chromium, as a student: one exercise of each kind answered with a classic mistake (built
// in node from the variant's statement, tests/site/slerp-mistakes.js) and then right, reading the feedback the page
// shows after each. The SLERP midpoint is answered as −q, which is right too. Screenshots of every panel at desktop
// width, and of two at phone width, go to test-output/screenshots/.
import { describeExercisesAsStudent } from './exercises-as-student.js';
import { MISTAKES } from '../site/slerp-mistakes.js';

/** The mistake each exercise is answered with first: the named one if its variant allows it, else the first. */
const first = (kind, preferred) => (v) => {
  const all = MISTAKES[kind](v.values);
  const code = preferred in all ? preferred : Object.keys(all)[0];
  return [code, all[code]];
};
const PLAN = {
  'slerp-at-t': first('slerp-at-t', 'euler-interpolation'),
  'which-path': first('which-path', 'nlerp-speed'),
  'lerp-norm': first('lerp-norm', 'lerp-unnormalized'),
  'slerp-midpoint': first('slerp-midpoint', 'long-way'),
  'slerp-omega': first('slerp-omega', 'omega-as-angle'),
  'sign-check': first('sign-check', 'long-way'),
  'slerp-speed': first('slerp-speed', 'omega-as-angle'),
};
const rightAnswer = (id, v) =>
  // −q is the same rotation: accepted
  id === 'slerp-midpoint' ? { fields: v.expected.fields.map((c) => String(-Number(c))) } : v.expected;

describeExercisesAsStudent({
  title: 'lesson 6 exercises, as a student',
  lessonId: 'slerp',
  landing: 'three-paths',
  student: { id: '21906666', name: 'Ken Shoemake' },
  plan: PLAN,
  rightAnswer,
  phoneShots: ['which-path', 'slerp-at-t'],
  typeset: true,
});
