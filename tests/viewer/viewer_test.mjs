// Browser tests of the HTML viewer (docs/viewer.md): each case's page is
// written by `hpn solve --html` (or `hpn render --html`) beside the same
// run's `--json --tree`, opened from file:// in headless Chromium through
// playwright-core, and checked: no console errors; as many timeline steps
// and tree nodes as the JSON run has; play reaches the last frame, whose
// body positions equal the JSON's final state; clicking a tree node
// highlights its steps; the first and last frames look like the golden
// screenshots (golden/*.png) within a tolerance.
//   node viewer_test.mjs HPN SOURCE_DIR OUT_DIR [--update]
import { chromium } from "playwright-core";
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";

const [hpn, src, out] = process.argv.slice(2, 5);
const update = process.argv.includes("--update");
const golden = path.join(src, "tests/viewer/golden");
const ex = path.join(src, "examples");
fs.mkdirSync(out, { recursive: true });

// Each case: a name, the command's arguments (the page and the JSON are
// written from the same arguments, so from the same run).
const cases = [
  { name: "wash", args: ["solve", `${ex}/wash/domain.hpn`, `${ex}/wash/problem.hpn`] },
  { name: "wash_faults", args: ["solve", `${ex}/wash/domain.hpn`, `${ex}/wash/problem.hpn`, "--fail-rate", "0.2", "--slip", "0.05", "--seed", "2"] },
  { name: "doorway", args: ["solve", `${ex}/doorway/domain.hpn`, `${ex}/doorway/problem.hpn`] },
  { name: "blocks", args: ["solve", `${ex}/blocks/blocks_hier.hpn`, `${ex}/blocks/sussman_hier.hpn`, "--peephole", "off"] },
  // A partially observed run: the key's three prior poses drawn at the start, its known pose at the end.
  { name: "belief", args: ["solve", `${ex}/belief/doorway.hpn`, `${ex}/belief/doorway_search.hpn`], modes: [3, 1] },
  { name: "world", args: ["render", `${ex}/clean_house/domain.hpn`, `${ex}/clean_house/problem.hpn`], world: true },
];

let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures++;
    console.log(`FAIL ${what}`);
  }
}
function countNodes(n) {
  return n ? 1 + n.children.reduce((a, c) => a + countNodes(c), 0) : 0;
}

// The share of pixels whose colour differs by more than `tol` in some channel,
// computed in the page from two PNGs (no image library needed).
async function pixelDiff(page, a, b) {
  return page.evaluate(async ([a64, b64]) => {
    const load = (s) => new Promise((res, rej) => {
      const img = new Image();
      img.onload = () => res(img);
      img.onerror = rej;
      img.src = "data:image/png;base64," + s;
    });
    const [ia, ib] = await Promise.all([load(a64), load(b64)]);
    if (ia.width !== ib.width || ia.height !== ib.height) return 1;
    const data = (img) => {
      const c = document.createElement("canvas");
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext("2d");
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, img.width, img.height).data;
    };
    const da = data(ia), db = data(ib);
    let differ = 0;
    for (let i = 0; i < da.length; i += 4) {
      if (Math.abs(da[i] - db[i]) > 40 || Math.abs(da[i + 1] - db[i + 1]) > 40 || Math.abs(da[i + 2] - db[i + 2]) > 40) differ++;
    }
    return differ / (da.length / 4);
  }, [a.toString("base64"), b.toString("base64")]);
}

const browser = await chromium.launch({
  executablePath: process.env.HPN_CHROMIUM || "/usr/bin/chromium",
  args: ["--no-sandbox", "--disable-gpu", "--font-render-hinting=none"],
});
try {
  for (const c of cases) {
    const html = path.join(out, `${c.name}.html`);
    const run = (extra) => {
      try {
        return execFileSync(hpn, c.args.concat(extra), { encoding: "utf8" });
      } catch (e) {
        return e.stdout;  // a run that does not reach its goal still writes its page
      }
    };
    run(["--html", html]);
    const json = c.world ? null : JSON.parse(run(["--json", "--tree"]));
    check(fs.existsSync(html), `${c.name}: page written`);
    const size = fs.statSync(html).size;
    check(size < 1024 * 1024, `${c.name}: page under 1 MB (${size} bytes)`);

    const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    const errors = [];
    page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
    page.on("pageerror", (e) => errors.push(String(e)));
    page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) errors.push("network: " + r.url()); });
    const t0 = Date.now();
    await page.goto("file://" + html);
    await page.waitForFunction(() => window.hpnViewer !== undefined);
    const openMs = Date.now() - t0;
    // The open time is printed, not asserted: under a parallel ctest on two
    // cores a page that opens in 0.5 s alone took 1.2 s. A page that never
    // opens fails waitForFunction's own 30 s timeout.

    const steps = json ? json.plan.length : 0;
    check((await page.evaluate(() => window.hpnViewer.steps)) === steps, `${c.name}: ${steps} steps in the viewer`);
    check((await page.locator("#timeline .cell").count()) === steps, `${c.name}: ${steps} timeline cells`);
    check((await page.locator("#steps li").count()) === steps, `${c.name}: ${steps} listed steps`);
    const nodes = json ? countNodes(json.tree) : 0;
    check((await page.locator("#tree .node").count()) === nodes, `${c.name}: ${nodes} tree nodes`);
    const failed = json ? json.plan.filter((s) => !s.ok).length : 0;
    check((await page.locator("#timeline .cell.failed").count()) === failed, `${c.name}: ${failed} failed steps marked`);

    const shot = async (label) => {
      const png = await page.screenshot();
      const file = path.join(golden, `${c.name}_${label}.png`);
      fs.writeFileSync(path.join(out, `${c.name}_${label}.png`), png);
      if (update) {
        fs.mkdirSync(golden, { recursive: true });
        fs.writeFileSync(file, png);
      } else if (!fs.existsSync(file)) {
        check(false, `${c.name}: golden ${path.basename(file)} missing (run tests/viewer/run.sh --update)`);
      } else {
        const d = await pixelDiff(page, png, fs.readFileSync(file));
        check(d < 0.02, `${c.name}: ${label} frame like golden (${(100 * d).toFixed(2)}% pixels differ)`);
      }
    };
    await shot("first");
    if (c.modes) {
      const n = await page.locator("g.belief g.mode").count();
      check(n === c.modes[0], `${c.name}: ${c.modes[0]} belief modes drawn at the start (${n})`);
    }

    if (steps > 0) {
      await page.selectOption("#speed", "10");
      await page.click("#play");
      await page.waitForFunction(() => document.body.dataset.atEnd === "true", null, { timeout: 60000 });
    }
    const finalBodies = (json && json.bodies) || [];
    const drawn = await page.evaluate(() => window.hpnViewer.bodies());
    for (const b of finalBodies) {
      if (b.held) continue;
      const d = drawn.find((x) => x.name === b.name);
      check(d && Math.abs(d.x - b.x) < 1e-3 && Math.abs(d.y - b.y) < 1e-3 && Math.abs(d.theta - b.theta) < 1e-3,
        `${c.name}: body ${b.name} at the JSON's final pose (bodies) (${b.x}, ${b.y}, ${b.theta}) after play` + (d ? `, drawn at (${d.x}, ${d.y}, ${d.theta})` : ""));
    }
    // The drawn transform too, not only the model behind it.
    if (finalBodies.length) {
      const b = finalBodies.find((x) => !x.held);
      if (b) {
        const tr = await page.locator(`g.body[data-name="${b.name}"]`).getAttribute("transform");
        check(tr && tr.startsWith(`translate(${b.x},${-b.y})`), `${c.name}: ${b.name} drawn at its final pose (${tr})`);
      }
    }
    if (c.modes) {
      const n = await page.locator("g.belief g.mode").count();
      check(n === c.modes[1], `${c.name}: ${c.modes[1]} belief modes drawn at the end (${n})`);
    }
    await shot("last");

    // A node with steps: clicking it highlights exactly those steps.
    const node = json ? await page.evaluate(() => {
      const all = Array.from(document.querySelectorAll("#tree .node"));
      const withSteps = all.map((d) => d.querySelector(".meta")).filter((m) => m && /steps \d+/.test(m.textContent));
      return withSteps.length > 1 ? withSteps[1].closest(".node").dataset.node : withSteps.length ? withSteps[0].closest(".node").dataset.node : null;
    }) : null;
    if (steps > 0) {
      check(node !== null, `${c.name}: a tree node with steps`);
      await page.click(`#tree .node[data-node="${node}"] > .head`);
      const meta = await page.locator(`#tree .node[data-node="${node}"] > .body > .meta`).textContent();
      const m = /steps (\d+)–(\d+)/.exec(meta);
      const want = m ? Number(m[2]) - Number(m[1]) + 1 : -1;
      check((await page.locator("#steps li.selected").count()) === want, `${c.name}: node ${node} highlights its ${want} steps`);
      check((await page.locator("#timeline .cell.selected").count()) === want, `${c.name}: node ${node} highlights ${want} timeline cells`);
      // And the current step highlights the node that made it.
      await page.click("#timeline .cell >> nth=0");
      check((await page.locator("#tree .node.current").count()) === 1, `${c.name}: the current step's node highlighted`);
    }
    check(errors.length === 0, `${c.name}: no console errors (${errors.join("; ")})`);
    await page.close();
    console.log(`${c.name}: ${steps} steps, ${nodes} nodes, ${size} bytes, opened in ${openMs} ms`);
  }
} finally {
  await browser.close();
}
if (failures) {
  console.log(`${failures} check(s) failed`);
  process.exit(1);
}
console.log(update ? "golden screenshots written" : "all viewer checks passed");
