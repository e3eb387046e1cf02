// Share links: the whole experiment in the page's address, as
//   #v1.<base64url(deflate-raw(JSON))>
// (docs/viewer.md, "Share links"). Used by the page (web/kgp.js; index.html loads this file
// first, as window.kgpShareLink) and by node (tests/web/share_link_fuzz.test.mjs, through
// require). Reading never throws: decode() resolves to {ok: true, text} with the experiment's
// JSON text, or to {ok: false, code, message} saying what is wrong with the link, for any
// input whatsoever. Both its length and the length of what it inflates to are bounded.
'use strict';

(function (root) {
  const VERSION = 'v1';
  /** Characters after "#v1." a link may have: more than any browser keeps in an address. */
  const MAX_LINK_CHARS = 1 << 21;
  /** Bytes of experiment JSON a link may inflate to (a deflate stream can inflate 1000-fold). */
  const MAX_TEXT_BYTES = 1 << 22;

  // What can be wrong with a link (the `code` of a failed decode()).
  const PROBLEMS = {
    none: 'the address holds no share link',
    cut: 'the link ends too early: it was probably cut when it was copied',
    version: 'the link was made by another version of KheperaGP',
    empty: 'the link holds no experiment',
    tooLong: `the link is longer than ${MAX_LINK_CHARS} characters`,
    base64: 'the link has been damaged: it holds characters a share link cannot hold',
    deflate: 'the link has been damaged or cut short: its data does not decompress',
    tooLarge: `the experiment in the link is larger than ${MAX_TEXT_BYTES >> 20} MB`,
    utf8: 'the link has been damaged: its experiment is not UTF-8 text',
  };

  const fail = (code, detail) => ({ ok: false, code, message: PROBLEMS[code] + (detail ? ` (${detail})` : '') });

  // base64url (and standard base64, which older tools write) without padding or with it.
  const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789';
  const SIXBITS = new Int8Array(128).fill(-1);
  for (let i = 0; i < ALPHABET.length; ++i) SIXBITS[ALPHABET.charCodeAt(i)] = i;
  SIXBITS['-'.charCodeAt(0)] = SIXBITS['+'.charCodeAt(0)] = 62;
  SIXBITS['_'.charCodeAt(0)] = SIXBITS['/'.charCodeAt(0)] = 63;

  function toBase64Url(bytes) {
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  }

  // The bytes of `text`, or a failure naming the first character that cannot be base64.
  function fromBase64Url(text) {
    const body = text.replace(/={1,2}$/, '');
    if (body.length % 4 === 1) return { failure: fail('cut') };  // no encoder ends a text so
    const bytes = new Uint8Array(Math.floor(body.length * 3 / 4));
    let bits = 0, count = 0, out = 0;
    for (let i = 0; i < body.length; ++i) {
      const c = body.charCodeAt(i);
      const v = c < 128 ? SIXBITS[c] : -1;
      if (v < 0) return { failure: fail('base64', `${JSON.stringify(body[i])} at character ${i + 1}`) };
      bits = (bits << 6) | v;
      count += 6;
      if (count >= 8) {
        count -= 8;
        bytes[out++] = (bits >> count) & 0xff;
      }
    }
    return { bytes };
  }

  // Inflates `bytes` (deflate-raw), stopping as soon as the output passes MAX_TEXT_BYTES.
  async function inflate(bytes) {
    const stream = new DecompressionStream('deflate-raw');
    const writer = stream.writable.getWriter();
    writer.write(bytes).catch(() => {});  // the reader reports the stream's errors
    writer.close().catch(() => {});
    const reader = stream.readable.getReader();
    const chunks = [];
    let total = 0;
    try {
      for (;;) {
        const { done, value } = await reader.read();
        if (done) break;
        total += value.length;
        if (total > MAX_TEXT_BYTES) {
          reader.cancel().catch(() => {});
          return { failure: fail('tooLarge') };
        }
        chunks.push(value);
      }
    } catch (e) {
      return { failure: fail('deflate') };
    }
    const all = new Uint8Array(total);
    let at = 0;
    for (const c of chunks) {
      all.set(c, at);
      at += c.length;
    }
    return { bytes: all };
  }

  /** The share link of `experimentJson` (written compactly) on the page at `pageUrl`. */
  async function encode(experimentJson, pageUrl) {
    const compact = new TextEncoder().encode(JSON.stringify(JSON.parse(experimentJson)));
    const packed = new Blob([compact]).stream().pipeThrough(new CompressionStream('deflate-raw'));
    const url = new URL(pageUrl);
    url.hash = VERSION + '.' + toBase64Url(new Uint8Array(await new Response(packed).arrayBuffer()));
    return url.toString();
  }

  /**
   * The experiment text of a link's hash ("#v1.…", as location.hash gives it; the "#" may be
   * left out): {ok: true, text} or {ok: false, code, message}, code one of Object.keys(PROBLEMS).
   * Code "none" means the hash is no share link at all (the page then ignores it).
   */
  async function decode(hash) {
    if (typeof hash !== 'string') return fail('none');
    const link = hash.startsWith('#') ? hash.slice(1) : hash;
    const head = /^v(\d*)(\.?)/.exec(link);
    if (!head || (head[1] === '' && link.length > 1)) return fail('none');  // "#view" is no link
    if (head[1] !== '' && head[1] !== VERSION.slice(1) && head[2]) return fail('version', `v${head[1]}; this page reads v1 links`);
    if (head[1] !== VERSION.slice(1) || !head[2]) return fail('cut');  // "#v", "#v1"
    const payload = link.slice(head[0].length);
    if (payload === '') return fail('empty');
    if (payload.length > MAX_LINK_CHARS) return fail('tooLong');
    const packed = fromBase64Url(payload);
    if (packed.failure) return packed.failure;
    const inflated = await inflate(packed.bytes);
    if (inflated.failure) return inflated.failure;
    try {
      return { ok: true, text: new TextDecoder('utf-8', { fatal: true }).decode(inflated.bytes) };
    } catch (e) {
      return fail('utf8');
    }
  }

  const api = { encode, decode, PROBLEMS, MAX_LINK_CHARS, MAX_TEXT_BYTES };
  root.kgpShareLink = api;
  if (typeof module === 'object' && module.exports) module.exports = api;
})(typeof window === 'object' ? window : globalThis);
