// A small PNG reader for the browser test's screenshots (8-bit RGB or RGBA, not interlaced: what
// Chromium writes) and the pixel statistics the test checks them with.
'use strict';
const zlib = require('zlib');

function decodePng(buf) {
  const signature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  if (buf.length < 8 || !buf.subarray(0, 8).equals(signature)) throw new Error('not a PNG file');
  let width = 0, height = 0, channels = 0;
  const idat = [];
  for (let o = 8; o + 8 <= buf.length;) {
    const len = buf.readUInt32BE(o);
    const type = buf.toString('latin1', o + 4, o + 8);
    const body = buf.subarray(o + 8, o + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      const depth = body[8], colour = body[9], interlace = body[12];
      if (depth !== 8 || (colour !== 2 && colour !== 6) || interlace !== 0)
        throw new Error(`unsupported PNG (bit depth ${depth}, colour type ${colour}, interlace ${interlace})`);
      channels = colour === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    o += 12 + len;
  }
  if (!channels) throw new Error('PNG without a header');
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  if (raw.length < height * (stride + 1)) throw new Error('PNG image data too short');
  const data = Buffer.alloc(height * stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = data.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? data.subarray((y - 1) * stride, y * stride) : null;
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? out[i - channels] : 0;
      const b = up ? up[i] : 0;
      const c = up && i >= channels ? up[i - channels] : 0;
      let v = line[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      } else if (filter !== 0) throw new Error(`bad PNG filter ${filter}`);
      out[i] = v & 255;
    }
  }
  return { width, height, channels, data };
}

const hex = (s) => [1, 3, 5].map((k) => parseInt(s.slice(k, k + 2), 16));

// Statistics of a decoded image: the share of pixels that differ from `background` (by more
// than `tolerance` summed over R, G, B), the number of distinct colours that each cover at least
// `share` of the image, and the number of pixels close to each colour of `probe` (name -> #rrggbb).
function pixelStats(img, { background, tolerance = 30, share = 0.0005, probe = {} }) {
  const bg = hex(background);
  const targets = Object.entries(probe).map(([name, c]) => [name, hex(c)]);
  const counts = new Map();
  const near = Object.fromEntries(targets.map(([name]) => [name, 0]));
  let differ = 0;
  const n = img.width * img.height;
  for (let i = 0; i < n; ++i) {
    const o = i * img.channels;
    const r = img.data[o], g = img.data[o + 1], b = img.data[o + 2];
    if (Math.abs(r - bg[0]) + Math.abs(g - bg[1]) + Math.abs(b - bg[2]) > tolerance) ++differ;
    const key = (r << 16) | (g << 8) | b;
    counts.set(key, (counts.get(key) || 0) + 1);
    for (const [name, t] of targets)
      if (Math.abs(r - t[0]) + Math.abs(g - t[1]) + Math.abs(b - t[2]) <= tolerance) ++near[name];
  }
  let major = 0;
  for (const c of counts.values()) if (c >= share * n) ++major;
  return { pixels: n, nonBackground: differ / n, coloursOverShare: major, coloursTotal: counts.size, near };
}

module.exports = { decodePng, pixelStats };
