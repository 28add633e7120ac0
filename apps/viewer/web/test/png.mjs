// A minimal PNG decoder (8-bit RGB/RGBA, non-interlaced: what Chromium's screenshots are), so
// the tests read the pixels of the screenshot itself rather than asking the page.
import { inflateSync } from 'node:zlib';

export function decodePng(buf) {
  if (buf.readUInt32BE(0) !== 0x89504e47) throw new Error('not a PNG');
  let pos = 8;
  let width = 0;
  let height = 0;
  let channels = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const depth = data[8];
      const colour = data[9];
      if (depth !== 8 || data[12] !== 0 || (colour !== 2 && colour !== 6)) throw new Error(`unsupported PNG (depth ${depth}, colour ${colour})`);
      channels = colour === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      idat.push(data);
    }
    pos += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(width * height * 4);
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? line[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let add = 0;
      if (f === 1) add = a;
      else if (f === 2) add = b;
      else if (f === 3) add = (a + b) >> 1;
      else if (f === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        add = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[i] = (line[i] + add) & 255;
    }
    for (let x = 0; x < width; ++x) {
      out[4 * (y * width + x)] = line[x * channels];
      out[4 * (y * width + x) + 1] = line[x * channels + 1];
      out[4 * (y * width + x) + 2] = line[x * channels + 2];
      out[4 * (y * width + x) + 3] = channels === 4 ? line[x * channels + 3] : 255;
    }
    prev = line;
  }
  return { width, height, data: out };
}

/// Pixel statistics: share of pixels away from the most common colour, and the number of distinct colours.
export function pixelStats(img) {
  const counts = new Map();
  const n = img.width * img.height;
  for (let i = 0; i < n; ++i) {
    const key = (img.data[4 * i] << 16) | (img.data[4 * i + 1] << 8) | img.data[4 * i + 2];
    counts.set(key, (counts.get(key) || 0) + 1);
  }
  let top = 0;
  for (const c of counts.values()) top = Math.max(top, c);
  return { nonBackground: 1 - top / n, colours: counts.size };
}

/// Pixels whose colour differs by more than `tol` in any channel.
export function differingPixels(a, b, tol = 24) {
  if (a.width !== b.width || a.height !== b.height) throw new Error('sizes differ');
  let n = 0;
  for (let i = 0; i < a.width * a.height; ++i) {
    for (let k = 0; k < 3; ++k) {
      if (Math.abs(a.data[4 * i + k] - b.data[4 * i + k]) > tol) {
        ++n;
        break;
      }
    }
  }
  return n;
}

/// Centroid of the pixels within `tol` of an RGB colour, or null.
export function colourCentroid(img, rgb, tol = 30) {
  let sx = 0;
  let sy = 0;
  let n = 0;
  for (let y = 0; y < img.height; ++y) {
    for (let x = 0; x < img.width; ++x) {
      const o = 4 * (y * img.width + x);
      if (Math.abs(img.data[o] - rgb[0]) <= tol && Math.abs(img.data[o + 1] - rgb[1]) <= tol && Math.abs(img.data[o + 2] - rgb[2]) <= tol) {
        sx += x;
        sy += y;
        ++n;
      }
    }
  }
  return n ? { x: sx / n, y: sy / n, n } : null;
}
