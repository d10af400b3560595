// Lesson 3's exercises in Chromium, as a student: one exercise of each kind answered with a classic mistake
// (built in node from the variant's statement, tests/site/rodrigues-mistakes.js) and then right, reading the
// feedback the page shows after each. The half turn is answered with the opposite axis, which is right too.
// Screenshots of every panel at desktop width, and of two at phone width, go to test-output/screenshots/.
import { describeExercisesAsStudent } from './exercises-as-student.js';
import { MISTAKES } from '../site/rodrigues-mistakes.js';

/** The mistake each exercise is answered with first, and the right answer to give after it. */
const PLAN = {
  'same-rotation': (v) => Object.entries(MISTAKES['same-rotation'](v.values, v.expected))[0],
  'rotate-by-rodrigues': (v) => [
    'sin-cos-swapped',
    MISTAKES['rotate-by-rodrigues'](v.values)['sin-cos-swapped'],
  ],
  'cross-matrix': (v) => ['cross-term-sign', MISTAKES['cross-matrix'](v.values)['cross-term-sign']],
  'matrix-from-axis-angle': (v) => [
    'degrees-radians',
    MISTAKES['matrix-from-axis-angle'](v.values)['degrees-radians'],
  ],
  'angle-from-trace': (v) => ['degrees-radians', MISTAKES['angle-from-trace'](v.values)['degrees-radians']],
  'axis-angle-from-matrix': (v) => [
    'acos-axis-sign',
    MISTAKES['axis-angle-from-matrix'](v.values, v.expected)['acos-axis-sign'],
  ],
  'half-turn-axis': (v) => [
    'unnormalized',
    MISTAKES['axis-angle-from-matrix'](v.values, v.expected).unnormalized,
  ],
};
const rightAnswer = (id, v) => {
  if (id !== 'half-turn-axis') return v.expected;
  // the other axis of the half turn: (180°, −u) is the same rotation
  const [x, y, z, deg] = v.expected.fields;
  return { fields: [x, y, z].map((c) => String(-Number(c))).concat(deg) };
};

describeExercisesAsStudent({
  title: 'lesson 3 exercises, as a student',
  lessonId: 'rodrigues',
  landing: 'non-uniqueness',
  student: { id: '21905678', name: 'Olinde Rodrigues' },
  plan: PLAN,
  rightAnswer,
  phoneShots: ['matrix-from-axis-angle', 'half-turn-axis'],
  typeset: true,
});
