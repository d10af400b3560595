/**
 * The core's API table (web/core/core-api-table.js) as the built site needs it: without its `doc` lines. The docs
 * are for scripts/generate-core-api.js (the .d.ts and docs/core-api.md) and the tests, which read the source; no
 * page shows them, and they were 4.3 KB gzipped of every page's core chunk (issue 11, page weight).
 *
 * Each `doc` is a string on one line (Prettier never breaks a string), on a line of its own (`doc: '…',`) or last in
 * an entry written on one line (`{ name, args, returns, doc: '…' }`): a doc left over after the cut stops the
 * build, so a doc written otherwise cannot ship by surprise or break the table.
 * @returns {import('vite').Plugin}
 */
export function coreTableWithoutDocsPlugin() {
  const TABLE = /[\\/]web[\\/]core[\\/]core-api-table\.js$/;
  const DOC_LINE = /^[ \t]*doc: (['"`])(?:\\.|(?!\1)[^\\\n])*\1,?\n/gm;
  const DOC_LAST = /,[ \t]*doc: (['"`])(?:\\.|(?!\1)[^\\\n])*\1(?=[ \t]*\})/g; // `{ name, args, returns, doc }`
  return {
    name: 'core-table-without-docs',
    apply: 'build',
    transform(code, id) {
      if (!TABLE.test(id)) return null;
      const cut = code.replace(DOC_LINE, '').replace(DOC_LAST, '');
      if (/\bdoc\s*:\s*['"`]/.test(cut))
        this.error(
          'core-api-table.js: a `doc` written otherwise than web/site-build/core-table-docs.js expects',
        );
      return { code: cut, map: null };
    },
  };
}
