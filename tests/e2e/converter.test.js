// The rotation converter (web/converter.html) as a reader uses it: reached from the home page, each paste format read
// into every other field, each field typed into, a bad input's message at its field, the wxyz/xyzw doubt shown side by
// side, the state in the address, copy buttons, both languages and both sizes. One page load, plus one for the link.
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { DESKTOP, PHONE, horizontalOverflow, launchBrowser, openPage, screenshot } from './browser.js';

const baseUrl = inject('baseUrl');
const AXE = createRequire(import.meta.url).resolve('axe-core/axe.min.js');
let browser;
beforeAll(async () => {
  browser = await launchBrowser({ locale: 'fr-FR' });
});
afterAll(() => browser?.close());

const H = '0.707106781'; // √2/2 as the fields write it (9 decimals)
/** 90° about y, in every field, as the page writes it (degrees, ZYX intrinsic, row by row, [w, x, y, z]). */
const QUARTER_TURN_ABOUT_Y = {
  quaternion: `${H}, 0, ${H}, 0`,
  matrix: '0, 0, 1\n0, 1, 0\n-1, 0, 0',
  axis: '0, 1, 0',
  angle: '90',
  rotationVector: '0, 1.570796327, 0',
  gibbs: '0, 1, 0',
  mrp: '0, 0.414213562, 0',
  euler: '0, 90, 0',
};

async function fieldValues(page) {
  return page.evaluate(
    (ids) => Object.fromEntries(ids.map((id) => [id, document.querySelector(`#cv-${id}`).value])),
    Object.keys(QUARTER_TURN_ABOUT_Y),
  );
}

async function paste(page, text) {
  await page.fill('#cv-paste', '');
  await page.fill('#cv-paste', text);
}

describe('the rotation converter', () => {
  it('reads every paste format into every field, explains what it refuses, keeps its state in the link', async () => {
    const { page, errors } = await openPage(browser.context);
    await browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], {
      origin: new URL(baseUrl).origin,
    });
    await page.setViewportSize(DESKTOP);
    await page.goto(baseUrl);
    await page.click('.converter-promo a');
    await page.waitForSelector('main[data-ready="true"]');
    expect(await page.textContent('h1')).toBe('Convertisseur de rotations');
    // every page's footer links here too
    expect(await page.getAttribute('.site-footer .converter-link', 'href')).toBe('./converter.html');

    const formats = [
      '[0.7071, 0, 0.7071, 0]',
      '0.7071 0 0.7071 0',
      'glm::quat(0.7071067811865476, 0, 0.7071067811865476, 0)',
      'THREE.Quaternion(0, 0.7071, 0, 0.7071)',
      'new THREE.Quaternion(0, 0.7071, 0, 0.7071);',
      `array([[ 6.123234e-17,  0.000000e+00,  1.000000e+00],
       [ 0.000000e+00,  1.000000e+00,  0.000000e+00],
       [-1.000000e+00,  0.000000e+00,  6.123234e-17]])`,
      '[[0, 0, 1, 5], [0, 1, 0, 6], [-1, 0, 0, 7], [0, 0, 0, 1]]',
    ];
    for (const text of formats) {
      await paste(page, text);
      await expect.poll(() => fieldValues(page), { message: text }).toEqual(QUARTER_TURN_ABOUT_Y);
      expect(await page.getAttribute('#cv-paste', 'aria-invalid')).toBeNull();
    }
    expect(await page.textContent('#cv-paste-msg')).toMatch(/Translation mise à part\s:\s\(5, 6, 7\)/);
    // the gimbal lock of ZYX at 90° is stated, with more triples of its family
    expect(await page.textContent('#cv-euler-msg')).toMatch(/Blocage de cardan en ZYX.*\(45, 90, 45\)/s);
    expect(await page.locator('#cv-euler-rows tr').count()).toBe(24);
    expect(await page.textContent('[data-library="scipy"] pre')).toContain(
      `Rotation.from_euler('ZYX', [0, 90, 0], degrees=True)`,
    );
    expect(await page.textContent('[data-library="three.js"] pre')).toMatch(
      /new Quaternion\(0, 0\.70710678118654\d, 0, 0\.70710678118654\d\)/,
    );

    // three.js Matrix4.elements (column by column) with the switch
    await page.check('input[name="matrix"][value="column"]');
    await paste(page, '[0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1]');
    await expect.poll(() => page.inputValue('#cv-quaternion')).toBe(`${H}, 0, ${H}, 0`);
    await page.check('input[name="matrix"][value="row"]');

    // away from a lock, the other triple of the same rotation
    await page.selectOption('#cv-euler-convention', 'ZXZ-i');
    await expect.poll(() => page.inputValue('#cv-euler')).toBe('90, 90, -90');
    expect(await page.textContent('#cv-euler-msg')).toMatch(/L’autre triplet .*\(-90, -90, 90\) degrés/);
    await page.selectOption('#cv-euler-convention', 'ZYX-i');

    // each field typed into
    const typed = [
      ['rotationVector', '0 0 1.5707963267948966'],
      ['gibbs', '0 0 1'],
      ['mrp', '0, 0, 0.41421356237'],
      ['euler', '90 0 0'],
    ];
    for (const [id, text] of typed) {
      await page.fill(`#cv-${id}`, text);
      await expect.poll(() => page.inputValue('#cv-quaternion'), { message: id }).toBe(`${H}, 0, 0, ${H}`);
    }
    await page.fill('#cv-axis', '1 1 0');
    await page.fill('#cv-angle', '180');
    await expect.poll(() => page.inputValue('#cv-quaternion')).toBe(`0, ${H}, ${H}, 0`);
    expect(await page.textContent('#cv-axis-msg')).toContain('l’axe a deux signes');
    expect(await page.textContent('#cv-gibbs-msg')).toContain('infini');

    // bad input: a message at the field, the rotation unchanged
    await paste(page, '0.5 0.5 abc 0.5');
    await expect.poll(() => page.textContent('#cv-paste-msg')).toMatch(/Le nombre n°\s3 \(«\sabc\s»\)/);
    expect(await page.getAttribute('#cv-paste', 'aria-invalid')).toBe('true');
    expect(await page.inputValue('#cv-quaternion')).toBe(`0, ${H}, ${H}, 0`);
    await paste(page, Array.from({ length: 17 }, () => '1').join(' '));
    await expect.poll(() => page.textContent('#cv-paste-msg')).toContain('17 nombres');
    await page.fill('#cv-quaternion', '0 0 0');
    await expect
      .poll(() => page.textContent('#cv-quaternion-msg'))
      .toContain('Il faut 4 nombres ici, pas 3.');
    await page.fill('#cv-matrix', '1 0 0\n0 1 0\n0 0 1.1');
    await expect
      .poll(() => page.textContent('#cv-matrix-msg'))
      .toContain('la rotation la plus proche est utilisée');

    // the order in doubt: both readings side by side, and the reader chooses
    await paste(page, '0 0 0 1');
    await page.waitForSelector('#cv-doubt:not([hidden])');
    const readings = await page.locator('.cv-reading').allTextContents();
    expect(readings[0]).toContain('180 degrés autour de (0, 0, 1)');
    expect(readings[1]).toContain('0 degrés');
    await page.click('[data-use-order="xyzw"]');
    await expect.poll(() => page.inputValue('#cv-quaternion')).toBe('0, 0, 0, 1');
    expect(await page.textContent('label[for="cv-quaternion"]')).toBe('Quaternion [x, y, z, w]');
    expect(await page.inputValue('#cv-angle')).toBe('0');

    // a rotation and conventions in the link, reproduced by a fresh page
    await paste(page, '[0.8, 0.2, -0.4, 0.4]');
    await page.selectOption('#cv-euler-convention', 'XYZ-e');
    await page.check('input[name="unit"][value="rad"]');
    await expect.poll(() => page.url()).toContain('euler=XYZ-e');
    const fields = await fieldValues(page);
    const link = page.url();
    expect(link).toContain('order=xyzw');
    const second = await openPage(browser.context);
    await second.page.goto(link);
    await second.page.waitForSelector('main[data-ready="true"]');
    expect(await fieldValues(second.page)).toEqual(fields);
    expect(await second.page.inputValue('#cv-euler-convention')).toBe('XYZ-e');
    await second.page.close();

    // copy buttons
    await page.click('[data-field="quaternion"] .cv-copy');
    await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toBe(fields.quaternion);

    await screenshot(page, 'converter-desktop-fr');
    expect(await horizontalOverflow(page)).toBe(0);
    await page.setViewportSize(PHONE);
    expect(await horizontalOverflow(page)).toBe(0);
    await screenshot(page, 'converter-phone-fr');

    // English: the same page, every word switched, a message in English
    await page.click('.language-switch button[data-lang="en"]');
    await expect.poll(() => page.textContent('h1')).toBe('Rotation converter');
    expect(await fieldValues(page)).toEqual(fields);
    await paste(page, 'abc');
    await expect.poll(() => page.textContent('#cv-paste-msg')).toContain('Number 1 (“abc”) cannot be read');
    expect(await horizontalOverflow(page)).toBe(0);
    await screenshot(page, 'converter-phone-en');
    await page.setViewportSize(DESKTOP);
    expect(await horizontalOverflow(page)).toBe(0);
    await screenshot(page, 'converter-desktop-en');
    // axe-core: no serious or critical violation, the order doubt shown (the order is [x, y, z, w] by now)
    await paste(page, '1 0 0 0');
    await page.waitForSelector('#cv-doubt:not([hidden])');
    await page.evaluate(readFileSync(AXE, 'utf8')); // not addScriptTag: the site's CSP refuses an inline script
    const violations = await page.evaluate(async () => {
      const result = await window.axe.run(document, { resultTypes: ['violations'] });
      return result.violations
        .filter((v) => v.impact === 'serious' || v.impact === 'critical')
        .map((v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`);
    });
    expect(violations).toEqual([]);
    expect(errors).toEqual([]);
  });
});
