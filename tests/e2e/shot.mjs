// Screenshots of a view: node tests/e2e/shot.mjs QUERY OUT.png [W H]
import { serve, launch } from './lib.mjs';
const [query = '', out = '/tmp/shot.png', w = '1280', h = '800'] = process.argv.slice(2);
const server = await serve();
const origin = `http://127.0.0.1:${server.address().port}`;
const { page, problems, close } = await launch(origin, { width: +w, height: +h });
await page.goto(`${origin}/index.html${query}`);
await page.waitForSelector('body[data-ready="true"]');
await page.waitForTimeout(2500);
await page.screenshot({ path: out, fullPage: !process.env.VIEWPORT });
console.log(JSON.stringify({ problems, view: await page.evaluate(() => document.body.dataset.view),
  sync: await page.evaluate(() => document.body.dataset.netSyncMs), url: page.url() }));
await close(); server.close();
