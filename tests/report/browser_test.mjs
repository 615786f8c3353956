// The report in a real headless browser (Debian's chromium, driven by playwright-core from web/node_modules):
//   node tests/report/browser_test.mjs --arena ARENA (--scenario SCENARIO.yaml | --result RESULT.json) --work DIR
//        [--risk-settings "battery=1;wind=1,communication=1,localization=1;battery=1"] [--screenshot PNG]
//        [--size 1440x1000]
// 1. with --scenario: `arena plan SCENARIO --out DIR/plan` (which writes result.json and report.html);
//    then `arena report RESULT.json -o DIR/report.html`;
// 2. the page loads with no console error, no page error and no request but the file:// of the report;
// 3. the 3D canvas is not blank (pixel statistics of a screenshot of it);
// 4. the page's selections on the shared test vectors (tests/data/vote_vectors.json: the paper's vote and the
//    arena selection) are the C++ ones, exactly;
// 5. the page shows the result's selection ("Selection: arena (...)" or "Selection: paper (...)", "paper" when
//    the result has none) with no consistency warning, and the clearance weight under arena;
// 6. with the wind slider at 1 (the other risks 0), the arena selection picks what `arena vote --risks wind=1
//    --selection arena` picks, and the toggle to paper what `--selection paper` picks; Reset goes back;
// 7. for each risk setting (battery risk 1 first), the risk sliders set as `arena vote --risks` reads it
//    (risks not named are 0) select the trajectory that `arena vote RESULT.json --risks SETTING` selects;
//    the settings must select at least two different trajectories, or the check would prove nothing;
// 8. `arena report --selection` of the other rule starts the page with that rule and its selection;
// 9. hover, click, profiles and the layer toggles do what they should.
// Exit 0 on success, 1 on failure, 77 (ctest SKIP_RETURN_CODE) when chromium is not installed.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { inflateSync } from 'node:zlib';

const here = dirname(fileURLToPath(import.meta.url));
const source = resolve(here, '../..');
const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const chromiumPath = process.env.ARENA_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromiumPath)) {
  console.log(`SKIP: ${chromiumPath} is not installed (scripts/setup.sh installs Debian's chromium)`);
  process.exit(77);
}
for (const k of ['arena', 'work']) if (!args[k]) throw new Error(`missing --${k}`);
if (!args.result === !args.scenario) throw new Error('give one of --scenario and --result');

let failures = 0;
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
};

let chromium;
try {
  ({ chromium } = createRequire(join(source, 'web/package.json'))('playwright-core'));
} catch (e) {
  console.log(`FAIL playwright-core is not installed in web/node_modules (the build runs npm ci there): ${e.message}`);
  process.exit(1);
}

// A minimal PNG decoder (8-bit greyscale/RGB/RGBA, non-interlaced: what Chromium writes).
function decodePng(buffer) {
  let pos = 8;
  let width = 0;
  let height = 0;
  let channels = 0;
  const idat = [];
  while (pos < buffer.length) {
    const length = buffer.readUInt32BE(pos);
    const type = buffer.toString('latin1', pos + 4, pos + 8);
    const body = buffer.subarray(pos + 8, pos + 8 + length);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      if (body[8] !== 8 || body[12] !== 0) throw new Error('PNG: only 8-bit non-interlaced');
      channels = { 0: 1, 2: 3, 4: 2, 6: 4 }[body[9]];
    } else if (type === 'IDAT') idat.push(body);
    pos += 12 + length;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, data: out };
}

// Distinct colours (5 bits per channel) and the share of pixels away from the most common colour.
function pixelStats(png) {
  const { width, height, channels, data } = png;
  const counts = new Map();
  const rgb = (i) => [data[i * channels], data[i * channels + 1], data[i * channels + 2]];
  for (let i = 0; i < width * height; ++i) {
    const [r, g, b] = rgb(i);
    const key = (r >> 3) * 1024 + (g >> 3) * 32 + (b >> 3);
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  const mode = [...counts.entries()].reduce((a, b) => (b[1] > a[1] ? b : a))[0];
  const bg = [(mode >> 10) * 8 + 4, ((mode >> 5) & 31) * 8 + 4, (mode & 31) * 8 + 4];
  let differing = 0;
  for (let i = 0; i < width * height; ++i) {
    const [r, g, b] = rgb(i);
    if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > 30) differing += 1;
  }
  return { colours: counts.size, differing: differing / (width * height) };
}

// `arena vote RESULT --risks SETTING [--selection METHOD]`: "selected N of M: ..." on its first line.
function selectedBy(result, setting, selection) {
  const extra = [...(setting === undefined ? [] : ['--risks', setting]), ...(selection ? ['--selection', selection] : [])];
  const out = execFileSync(args.arena, ['vote', result, ...extra], { encoding: 'utf8' });
  const m = /^selected (\d+) of \d+/m.exec(out);
  if (!m) throw new Error(`arena vote: cannot read the selected index from: ${out}`);
  return Number(m[1]);
}

// "wind=1,battery=0.5" -> {wind: 1, communication: 0, localization: 0, battery: 0.5} (as arena vote reads it)
function risksOf(setting) {
  const risks = { wind: 0, communication: 0, localization: 0, battery: 0 };
  for (const item of setting.split(',').filter(Boolean)) {
    const [name, value] = item.split('=');
    if (!(name in risks)) throw new Error(`unknown risk ${name}`);
    risks[name] = Number(value);
  }
  return risks;
}

mkdirSync(args.work, { recursive: true });
let result = args.result;
if (args.scenario) {
  const out = join(resolve(args.work), 'plan');
  rmSync(out, { recursive: true, force: true });
  execFileSync(args.arena, ['plan', args.scenario, '--out', out, '--quiet'], { stdio: 'inherit' });
  result = join(out, 'result.json');
  check(existsSync(result) && existsSync(join(out, 'report.html')), `arena plan wrote ${result} and the report beside it`);
}
const html = join(resolve(args.work), 'report.html');
rmSync(html, { force: true });
execFileSync(args.arena, ['report', result, '-o', html], { stdio: 'inherit' });
check(existsSync(html), `arena report wrote ${html}`);
const settings = (args['risk-settings'] || 'battery=1;wind=1,communication=1,localization=1;battery=1').split(';');
const expected = settings.map((setting) => selectedBy(result, setting));
const trajectories = JSON.parse(readFileSync(result, 'utf8')).pareto.length;
check(trajectories < 2 || new Set(expected).size >= 2,
  `the risk settings select different trajectories in the C++ vote (${settings.map((x, i) => `${x}: ${expected[i]}`).join('; ')})`);
const vectors = JSON.parse(readFileSync(join(source, 'tests/data/vote_vectors.json'), 'utf8'));
const resultSelection = JSON.parse(readFileSync(result, 'utf8')).selection ?? 'paper';
const otherSelection = resultSelection === 'arena' ? 'paper' : 'arena';
const windExpected = { arena: selectedBy(result, 'wind=1', 'arena'), paper: selectedBy(result, 'wind=1', 'paper') };
const otherExpected = selectedBy(result, undefined, otherSelection); // at the result's own risks
const activeText = {
  arena: 'Selection: arena (risk response monotone by construction)',
  paper: "Selection: paper (the paper's rank vote)",
};
// The same page started with the other rule (arena report --selection).
const otherHtml = join(resolve(args.work), `report-${otherSelection}.html`);
rmSync(otherHtml, { force: true });
execFileSync(args.arena, ['report', result, '-o', otherHtml, '--selection', otherSelection], { stdio: 'inherit' });
check(existsSync(otherHtml), `arena report --selection ${otherSelection} wrote ${otherHtml}`);

const tStart = Date.now();
const stamp = (what) => console.log(`  [${((Date.now() - tStart) / 1000).toFixed(1)} s] ${what}`);
const profile = mkdtempSync(join(tmpdir(), 'arena-report-chromium-'));
const [width, height] = (args.size || '1600x1250').split('x').map(Number);
const context = await chromium.launchPersistentContext(profile, {
  executablePath: chromiumPath,
  headless: true,
  viewport: { width, height },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync'],
});
stamp('chromium started');
try {
  const page = context.pages()[0] || (await context.newPage());
  const problems = [];
  const requests = [];
  const url = pathToFileURL(html).href;
  const otherUrl = pathToFileURL(otherHtml).href;
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  await context.route('**/*', (route) => {
    const u = route.request().url();
    requests.push(u);
    return u === url || u === otherUrl ? route.continue() : route.abort();
  });
  page.on('request', (r) => requests.push(r.url()));
  const t0 = Date.now();
  await page.goto(url, { waitUntil: 'load' });
  console.log(`loaded in ${Date.now() - t0} ms`);
  await page.waitForFunction(() => document.body.dataset.ready === 'true' && window.arenaReport && window.arenaReport.rendered() > 0, null, { timeout: 60000 });
  console.log(`ready and rendered in ${Date.now() - t0} ms`);
  await page.waitForTimeout(300);
  check(problems.length === 0, `no console or page error${problems.length ? `: ${problems.join(' | ')}` : ''}`);
  const foreign = requests.filter((u) => u !== url);
  check(foreign.length === 0 && requests.includes(url), `no request but the report itself (${[...new Set(requests)].join(', ')}${foreign.length ? `: ${foreign.join(', ')}` : ''})`);

  stamp('loaded');
  const canvas = page.locator('#scene canvas');
  const stats = pixelStats(decodePng(await canvas.screenshot()));
  check(stats.colours >= 50 && stats.differing >= 0.03,
    `the 3D canvas is not blank (${stats.colours} colours, ${(100 * stats.differing).toFixed(1)} % of pixels off the background)`);

  stamp('canvas checked');
  const mismatches = await page.evaluate((cases) => {
    const bad = [];
    cases.forEach((c, n) => {
      const k = window.arenaReport.coefficientsFromRisks(c.risks, c.base_coefficients);
      const v = window.arenaReport.vote(c.front, k);
      const same = ['time', 'safety', 'energy'].every((o) => k[o] === c.coefficients[o]) && v.index === c.selected &&
        v.scores.every((s, i) => s === c.scores[i]);
      if (!same) bad.push(n);
    });
    return bad;
  }, vectors.cases);
  check(mismatches.length === 0, `the page's vote equals the C++ vote on ${vectors.cases.length} shared vectors${mismatches.length ? ` (cases ${mismatches.join(', ')} differ)` : ''}`);
  const arenaMismatches = await page.evaluate((cases) => {
    const bad = [];
    cases.forEach((c, n) => {
      const members = c.members.map((m) => ({
        objectives: [m.objectives.time, m.objectives.safety, m.objectives.energy], duration_s: m.metrics.duration_s,
        energy_J: m.metrics.energy_J, min_clearance_m: m.metrics.min_clearance_m, mean_clearance_m: m.metrics.mean_clearance_m,
      }));
      const s = window.arenaReport.selectMember('arena', members, c.risks, c.base_coefficients);
      const same = ['time', 'safety', 'energy', 'clearance'].every((o) => s.coefficients[o] === c.coefficients[o]) &&
        s.index === c.selected && s.scores.length === c.scores.length && s.scores.every((x, i) => x === c.scores[i]);
      if (!same) bad.push(n);
    });
    return bad;
  }, vectors.arena_cases);
  check(arenaMismatches.length === 0, `the page's arena selection equals the C++ one on ${vectors.arena_cases.length} shared vectors${arenaMismatches.length ? ` (cases ${arenaMismatches.join(', ')} differ)` : ''}`);

  // The active selection, as the page shows it.
  const shown = () => page.evaluate(() => ({
    text: document.getElementById('selection-active').textContent,
    method: window.arenaReport.selection(),
    checked: document.querySelector('input[name="selection"]:checked')?.value,
    weights: [...document.querySelectorAll('#coefficients .kbar span')].map((e) => e.dataset.weight),
    values: document.querySelector('#coefficients .kvalues')?.textContent || '',
    selected: Number(document.getElementById('vote-selected').dataset.index),
    warning: document.getElementById('warning').hidden ? '' : document.getElementById('warning').textContent,
  }));
  const atLoad = await shown();
  check(atLoad.text === activeText[resultSelection] && atLoad.method === resultSelection && atLoad.checked === resultSelection,
    `the page shows the result's selection: "${atLoad.text}" (toggle at ${atLoad.checked})`);
  check(atLoad.warning === '', `no consistency warning for the result's own risks and rule${atLoad.warning ? `: ${atLoad.warning}` : ''}`);
  const clearanceShown = (state) => state.weights.includes('clearance') && state.values.includes('k_C');
  check(clearanceShown(atLoad) === (resultSelection === 'arena'),
    `the coefficients show the clearance weight under arena only (${atLoad.weights.join(', ')}: ${atLoad.values})`);

  stamp('vectors checked');
  const setRisks = (risks) => page.evaluate((r) => {
    for (const [name, value] of Object.entries(r)) {
      const input = document.querySelector(`input[name="${name}"][data-group="risk"]`);
      input.value = String(value);
      input.dispatchEvent(new Event('input', { bubbles: true }));
    }
  }, risks);
  // Wind 1 (the other risks 0) under each rule, switched with the toggle.
  const toggle = (method) => page.locator('#selection label').filter({ hasText: method }).click();
  await toggle('arena');
  await setRisks(risksOf('wind=1'));
  const windArena = await shown();
  check(windArena.method === 'arena' && windArena.text === activeText.arena && clearanceShown(windArena),
    `the toggle selects arena: "${windArena.text}" (${windArena.values})`);
  check(windArena.selected === windExpected.arena,
    `wind = 1 under arena selects trajectory ${windArena.selected} in the page; arena vote --risks wind=1 --selection arena selects ${windExpected.arena}`);
  await toggle('paper');
  const windPaper = await shown();
  check(windPaper.method === 'paper' && windPaper.text === activeText.paper && windPaper.checked === 'paper' && !clearanceShown(windPaper),
    `the toggle selects paper: "${windPaper.text}" (${windPaper.values})`);
  check(windPaper.selected === windExpected.paper,
    `wind = 1 under paper selects trajectory ${windPaper.selected} in the page; arena vote --risks wind=1 --selection paper selects ${windExpected.paper}`);
  check(windExpected.arena !== windExpected.paper || trajectories < 2,
    `the two rules select different trajectories at wind = 1 (arena ${windExpected.arena}, paper ${windExpected.paper}), so that the toggle is seen to act`);
  await page.locator('#reset').click();
  const reset = await shown();
  check(reset.method === resultSelection && reset.selected === Number(JSON.parse(readFileSync(result, 'utf8')).selected),
    `Reset returns to the result's rule and selection (${reset.method}, trajectory ${reset.selected})`);

  let after = Number(await page.getAttribute('#vote-selected', 'data-index'));
  for (const [n, setting] of settings.entries()) {
    await setRisks(risksOf(setting));
    after = Number(await page.getAttribute('#vote-selected', 'data-index'));
    check(after === expected[n], `risks ${setting} (others 0) select trajectory ${after} in the page; arena vote --risks ${setting} selects ${expected[n]}`);
  }
  stamp('risk sliders moved');

  const dots = page.locator('#projections svg circle.pt');
  if ((await dots.count()) > 1) {
    const target = after === 0 ? 1 : 0;
    await page.locator(`#projections svg:first-child circle.pt[data-index="${target}"]`).dispatchEvent('click');
    const h = await page.evaluate(() => window.arenaReport.highlighted());
    check(h === target, `clicking point ${target} of a projection highlights it (highlighted ${h})`);
    await page.locator(`#projections svg:first-child circle.pt[data-index="${target}"]`).dispatchEvent('click');
  }
  const points = await page.evaluate(() => ['speed', 'accel', 'clearance'].map((k) => {
    const d = document.querySelector(`#profile-${k} path.series.selected`)?.getAttribute('d') || '';
    return (d.match(/[ML]/g) || []).length;
  }));
  const samples = await page.evaluate(() => window.arenaReport.report.report.profile_samples);
  check(points.every((n) => n === samples), `the three profiles are drawn with ${samples} samples each (${points.join(', ')})`);

  const point = page.locator('#projections svg:first-child circle.pt[data-index="0"]');
  await point.hover();
  const tip = await page.evaluate(() => ({ hidden: document.getElementById('tooltip').hidden, text: document.getElementById('tooltip').textContent }));
  check(!tip.hidden && tip.text.startsWith('trajectory 0') && tip.text.includes('min'), `hovering a point shows its metrics (${tip.text.slice(0, 60)}...)`);

  await page.evaluate(() => window.scrollTo(0, 0));
  const withVoxels = pixelStats(decodePng(await canvas.screenshot()));
  const frames = await page.evaluate(() => window.arenaReport.rendered());
  await page.locator('input[name="layer-voxels"]').uncheck();
  await page.waitForFunction((n) => window.arenaReport.rendered() > n, frames);
  await page.waitForTimeout(200);
  const without = pixelStats(decodePng(await canvas.screenshot()));
  check(without.differing < withVoxels.differing * 0.8, `hiding the voxels clears the view (${(100 * withVoxels.differing).toFixed(1)} % -> ${(100 * without.differing).toFixed(1)} % of pixels off the background)`);
  await page.locator('input[name="layer-voxels"]').check();

  check(problems.length === 0, `still no console or page error after the interactions${problems.length ? `: ${problems.join(' | ')}` : ''}`);

  if (args.screenshot) {
    await page.locator('#reset').click();
    await page.evaluate(() => window.scrollTo(0, 0));
    await page.waitForTimeout(500);
    await page.screenshot({ path: args.screenshot, fullPage: false });
    console.log(`screenshot: ${args.screenshot}`);
  }
  // The page written with `arena report --selection` of the other rule starts with that rule.
  await page.goto(otherUrl, { waitUntil: 'load' });
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 60000 });
  const other = await shown();
  check(other.method === otherSelection && other.text === activeText[otherSelection] && other.checked === otherSelection,
    `arena report --selection ${otherSelection}: the page starts with "${other.text}"`);
  check(other.selected === otherExpected && other.warning === '',
    `arena report --selection ${otherSelection}: trajectory ${other.selected} selected, as arena vote --selection ${otherSelection} (${otherExpected}), no warning${other.warning ? `: ${other.warning}` : ''}`);
  check(problems.length === 0, `no console or page error on the page of --selection ${otherSelection}${problems.length ? `: ${problems.join(' | ')}` : ''}`);

  stamp('interactions done');
} finally {
  await context.close();
  rmSync(profile, { recursive: true, force: true });
}
stamp('chromium closed');
console.log(`${failures === 0 ? 'PASS' : 'FAIL'}: report browser test, ${failures} failed check(s)`);
process.exit(failures === 0 ? 0 : 1);
