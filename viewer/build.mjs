// Bundles the viewer (three.js and src/) and copies Swagger UI and ReDoc into swivel/viewer/static, then writes
// BUILD.json: the SHA-256 of every input and output, so a test can tell that the committed bundle is current.
import { build } from 'esbuild';
import { createHash } from 'node:crypto';
import { copyFileSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';

const here = new URL('.', import.meta.url).pathname;
// `--out DIR` builds elsewhere (the reproducibility check compares that with the committed bundle)
const flag = process.argv.indexOf('--out');
const out = flag > 0 ? resolve(process.argv[flag + 1]) : join(here, '..', 'swivel', 'viewer', 'static');
const wanted = readFileSync(join(here, '.nvmrc'), 'utf8').trim().split('.')[0];
if (process.versions.node.split('.')[0] !== wanted) throw new Error(`node ${process.versions.node}: the bundle is built with node ${wanted}.x (viewer/.nvmrc)`);
const sha256 = (path) => createHash('sha256').update(readFileSync(path)).digest('hex');
const files = (dir) => readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? files(join(dir, e.name)) : [join(dir, e.name)]));

mkdirSync(join(out, 'docs'), { recursive: true });
await build({
  entryPoints: [join(here, 'src', 'main.js')],
  bundle: true,
  minify: true,
  format: 'esm',
  target: ['es2022'],
  legalComments: 'linked',
  outfile: join(out, 'viewer.js'),
  logLevel: 'warning',
});
for (const name of ['index.html', 'key.html', 'viewer.css']) copyFileSync(join(here, 'src', name), join(out, name));
const docs = {
  'swagger-ui-dist/swagger-ui-bundle.js': 'swagger-ui-bundle.js',
  'swagger-ui-dist/swagger-ui.css': 'swagger-ui.css',
  'swagger-ui-dist/favicon-32x32.png': 'favicon-32x32.png',
  'swagger-ui-dist/LICENSE': 'swagger-ui.LICENSE.txt',
  'redoc/bundles/redoc.standalone.js': 'redoc.standalone.js',
  'redoc/bundles/redoc.standalone.js.LICENSE.txt': 'redoc.standalone.js.LICENSE.txt',
  'redoc/LICENSE': 'redoc.LICENSE.txt',
};
for (const [from, to] of Object.entries(docs)) copyFileSync(join(here, 'node_modules', from), join(out, 'docs', to));
// ReDoc's side menu always loads a "Built with Redocly" logo from its CDN: point it at an empty inline image so
// the manual makes no request off the machine (the build fails if an upgrade moves the string).
const redoc = join(out, 'docs', 'redoc.standalone.js');
const logo = 'https://cdn.redoc.ly/redoc/logo-mini.svg';
const source = readFileSync(redoc, 'utf8');
if (!source.includes(logo)) throw new Error(`${logo} not found in redoc.standalone.js: check the patch`);
writeFileSync(redoc, source.split(logo).join("data:image/svg+xml,%3Csvg xmlns='http://www.w3.org/2000/svg'/%3E"));

const inputs = ['package.json', 'package-lock.json', 'build.mjs', '.nvmrc', '.npmrc', ...files(join(here, 'src')).map((p) => relative(here, p))].sort();
const outputs = files(out).map((p) => relative(out, p)).filter((p) => p !== 'BUILD.json').sort();
const lock = JSON.parse(readFileSync(join(here, 'package-lock.json'), 'utf8'));
const versions = Object.fromEntries(['three', 'swagger-ui-dist', 'redoc', 'esbuild'].map((n) => [n, lock.packages[`node_modules/${n}`].version]));
const manifest = {
  note: 'written by `make viewer` (viewer/build.mjs); tests/test_viewer_bundle.py checks these hashes',
  versions,
  inputs: Object.fromEntries(inputs.map((p) => [p.split('\\').join('/'), sha256(join(here, p))])),
  outputs: Object.fromEntries(outputs.map((p) => [p.split('\\').join('/'), sha256(join(out, p))])),
};
writeFileSync(join(out, 'BUILD.json'), JSON.stringify(manifest, null, 1) + '\n');
console.log(`viewer bundle: ${outputs.length} files in ${relative(process.cwd(), out) || out}`);
