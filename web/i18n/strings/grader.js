/**
 * The grader's reasons and summary lines (web/grader/messages.js, where the command line reads them), merged into
 * the site's table so that a page of the site (the class report, a grading page) words them in its language and
 * the strings test checks them like every other string.
 */
export { STRINGS } from '../../grader/messages.js';
