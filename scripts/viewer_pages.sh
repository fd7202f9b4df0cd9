#!/usr/bin/env bash
# Regenerates the examples' viewer pages in docs/viewer/ (linked from the
# README) and the README's screenshot of one of them.
#   scripts/viewer_pages.sh [BUILD/cli/hpn]
set -eu
cd "$(dirname "$0")/.."
hpn=${1:-build/cli/hpn}
out=docs/viewer
mkdir -p "$out"
ex=examples
"$hpn" solve $ex/wash/domain.hpn $ex/wash/problem.hpn --html $out/wash.html > /dev/null
"$hpn" solve $ex/wash/domain.hpn $ex/wash/problem.hpn --fail-rate 0.2 --slip 0.05 --seed 2 \
  --html $out/wash_faults.html > /dev/null
for d in swap doorway wash_all clean_house clean_and_tidy; do
  "$hpn" solve $ex/$d/domain.hpn $ex/$d/problem.hpn --html $out/$d.html > /dev/null || true
done
"$hpn" solve $ex/blocks/blocks_hier.hpn $ex/blocks/sussman_hier.hpn --peephole off --html $out/sussman.html > /dev/null
ls -l $out/*.html | awk '{print $5, $9}'
# The screenshot: the wash run in the middle of step 8, robot carrying a body.
if [ -x /usr/bin/chromium ] && [ -d tests/viewer/node_modules/playwright-core ]; then
  node - "$PWD/$out/wash.html" "$PWD/$out/wash.png" <<'JS'
const { chromium } = require(process.cwd() + "/tests/viewer/node_modules/playwright-core");
(async () => {
  const [page, png] = process.argv.slice(2);
  const b = await chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox"] });
  const p = await b.newPage({ viewport: { width: 1280, height: 800 } });
  await p.goto("file://" + page);
  await p.evaluate(() => window.hpnViewer.setTime(7.7));
  await p.screenshot({ path: png });
  await b.close();
})();
JS
  echo "wrote $out/wash.png"
fi
