// Screenshots of a view: node tests/e2e/shot.mjs QUERY OUT.png [W H]
// HOVER=CANVAS,FX,FY (e.g. stability-map,0.3,0.6) first waits for that map
// to finish and points at that fraction of its plotting area (FY from the
// bottom), so the shot shows the map's readout.
import { serve, launch } from './lib.mjs';
import { hoverMap } from './map-hover.mjs';
const [query = '', out = '/tmp/shot.png', w = '1280', h = '800'] = process.argv.slice(2);
const server = await serve();
const origin = `http://127.0.0.1:${server.address().port}`;
const { page, problems, close } = await launch(origin, { width: +w, height: +h });
await page.goto(`${origin}/index.html${query}`);
await page.waitForSelector('body[data-ready="true"]');
await page.waitForTimeout(2500);
if (process.env.HOVER) {
  const [canvas, fx, fy] = process.env.HOVER.split(',');
  await page.waitForFunction((id) => {
    const d = document.getElementById(id).dataset;
    return d.state === 'done' && d.job === d.posted;
  }, canvas, { timeout: 240000 });
  const readout = canvas === 'stability-map' ? 'map-readout' : 'net-map-readout';
  await hoverMap(page, canvas, readout, +fx, +fy);
}
await page.screenshot({ path: out, fullPage: !process.env.VIEWPORT });
console.log(JSON.stringify({ problems, view: await page.evaluate(() => document.body.dataset.view),
  sync: await page.evaluate(() => document.body.dataset.netSyncMs), url: page.url() }));
await close(); server.close();
