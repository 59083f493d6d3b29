// Opens a cto result in the Foxglove Studio 1.48 web build in headless chromium, saves a
// screenshot of the 3D panel and prints one JSON line: {"problems": the text of the sidebar's
// Problems tab, "playerProblems": console lines about player problems, "settingsErrors": errors the
// panels logged for their settings tree ("[topics > /tf] ..."), "errors": page errors}.
// usage: CHROMIUM=/usr/bin/chromium CTO_VIEWER_CACHE=<setup.sh's cache> node view.mjs URL SCREENSHOT.png
import { createRequire } from "node:module";
import path from "node:path";

const [url, screenshot] = process.argv.slice(2);
const require = createRequire(path.join(process.env.CTO_VIEWER_CACHE, "node_modules", "_"));
const puppeteer = require("puppeteer-core");
const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM,
  headless: true,
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  defaultViewport: { width: 1600, height: 1000 },
});
try {
  const page = await browser.newPage();
  const [playerProblems, settingsErrors, errors] = [[], [], []];
  page.on("console", (m) => {
    if (m.text().includes("Player problem")) playerProblems.push(m.text());
    if (/^\[[^\]]+ > [^\]]*\]/.test(m.text())) settingsErrors.push(m.text());
  });
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(url, { waitUntil: "load" });
  // Loaded once Raw Messages shows /state at the seek time; then give the 3D panel time to draw.
  await page.waitForFunction(() => document.body.innerText.includes("cto.State @"), { timeout: 90000 });
  await sleep(6000);
  const tiles = await page.$$(".mosaic-tile:not(:has(.mosaic-tile))");
  const titles = await Promise.all(tiles.map((t) => t.evaluate((e) => e.innerText.split("\n")[0])));
  await tiles[titles.indexOf("3D")].screenshot({ path: screenshot });
  await page.evaluate(() => [...document.querySelectorAll('[role="tab"]')].find((t) => t.innerText === "Problems").click());
  await sleep(1000);
  const problems = await page.evaluate(() => document.querySelector('[role="tabpanel"]')?.innerText ?? document.body.innerText);
  console.log(JSON.stringify({ problems, playerProblems, settingsErrors, errors }));
} finally {
  await browser.close();
}
