/* io_png_rle.c - the PNG writer of level 1 (io_png_rle.h): rendered frames to disk about twice as
 * fast as zlib's level 1, for a few per cent more bytes (bench_render's encode, docs/rendering.md).
 *
 * Each scanline takes the Sub filter (the byte minus the same channel's byte one pixel left), so
 * the road's and the sky's smooth shades become runs of equal small differences. The deflate
 * stream (RFC 1951) holds literals and repeats of the byte before (distance 1, lengths 3-258),
 * no other matches: one scan, no hash table. Its dynamic Huffman blocks, each of at least
 * BLOCK_TOKENS symbols ending at a scanline, follow the frame's parts (sky, road, vehicle). The
 * output is a function of the pixels alone. */
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <zlib.h>

#include "io_png_rle.h"

#define RUN_MIN 3
#define RUN_MAX 258
#define BLOCK_TOKENS 32768
#define NLITLEN 286 /* literal/length symbols: 0-255, end of block 256, lengths 257-285 */

/* ---------------------------------------------------------------- bits, LSB first */
typedef struct bit_out {
    uint8_t *p;   /* next byte; 8 bytes of room past the data */
    uint64_t acc; /* bits not yet stored, fewer than 32 between calls */
    int n;
} bit_out;

static inline void put_bits(bit_out *b, uint64_t v, int n) {
    b->acc |= v << b->n;
    b->n += n;
    if (b->n >= 32) {
        memcpy(b->p, &b->acc, 8); /* little-endian: the low 4 bytes are the next 32 bits */
        b->p += 4;
        b->acc >>= 32;
        b->n -= 32;
    }
}

/* ---------------------------------------------------------------- Huffman codes */
typedef struct sym_freq {
    uint32_t f;
    int s;
} sym_freq;

static int cmp_sym_freq(const void *a, const void *b) {
    const sym_freq *x = a, *y = b;
    if (x->f != y->f)
        return x->f < y->f ? -1 : 1;
    return x->s - y->s;
}

/* code lengths of at most maxlen bits for the n symbols with frequencies freq (0: unused): a
 * Huffman tree (two queues over the sorted leaves); where it is too deep, the frequencies are
 * halved (kept nonzero) and the tree built again */
static void code_lengths(const uint32_t *freq, int n, int maxlen, uint8_t *len) {
    uint32_t f[NLITLEN], w[2 * NLITLEN];
    int parent[2 * NLITLEN], depth[2 * NLITLEN];
    sym_freq leaf[NLITLEN];
    memcpy(f, freq, (size_t)n * sizeof f[0]);
    for (;;) {
        int m = 0;
        for (int i = 0; i < n; i++) {
            len[i] = 0;
            if (f[i]) {
                leaf[m].f = f[i];
                leaf[m++].s = i;
            }
        }
        if (m == 1) { /* one symbol: one code of one bit (inflate accepts it) */
            len[leaf[0].s] = 1;
            return;
        }
        qsort(leaf, (size_t)m, sizeof leaf[0], cmp_sym_freq);
        for (int i = 0; i < m; i++)
            w[i] = leaf[i].f;
        int li = 0, qi = m, qn = m; /* next leaf, next internal node, nodes made */
        for (int k = 0; k < m - 1; k++) {
            int a = (li < m && (qi >= qn || w[li] <= w[qi])) ? li++ : qi++;
            int c = (li < m && (qi >= qn || w[li] <= w[qi])) ? li++ : qi++;
            w[qn] = w[a] + w[c];
            parent[a] = parent[c] = qn++;
        }
        int deep = 0;
        depth[qn - 1] = 0;
        for (int i = qn - 2; i >= 0; i--)
            depth[i] = depth[parent[i]] + 1;
        for (int i = 0; i < m; i++) {
            len[leaf[i].s] = (uint8_t)depth[i];
            deep |= depth[i] > maxlen;
        }
        if (!deep)
            return;
        for (int i = 0; i < n; i++)
            if (f[i])
                f[i] = (f[i] >> 1) | 1;
    }
}

/* the canonical codes of RFC 1951 3.2.2, bit-reversed for LSB-first output */
static void canonical_codes(const uint8_t *len, int n, uint32_t *code) {
    int count[16] = {0}, next[16] = {0};
    for (int i = 0; i < n; i++)
        count[len[i]]++;
    count[0] = 0;
    for (int b = 1, c = 0; b < 16; b++) {
        c = (c + count[b - 1]) << 1;
        next[b] = c;
    }
    for (int i = 0; i < n; i++) {
        if (!len[i])
            continue;
        uint32_t v = (uint32_t)next[len[i]]++, r = 0;
        for (int k = 0; k < len[i]; k++, v >>= 1)
            r = (r << 1) | (v & 1);
        code[i] = r;
    }
}

/* ---------------------------------------------------------------- deflate blocks */
static const uint16_t len_base[29] = {3,  4,  5,  6,   7,   8,   9,   10,  11, 13,
                                      15, 17, 19, 23,  27,  31,  35,  43,  51, 59,
                                      67, 83, 99, 115, 131, 163, 195, 227, 258};
static const uint8_t len_extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                      2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};

typedef struct rle_enc {
    bit_out b;
    uint16_t *tok; /* < 256 a literal, else a run of tok - 256 bytes */
    size_t nt;
    uint16_t sym[256 + RUN_MAX + 1]; /* token -> literal/length symbol */
} rle_enc;

/* the tokens so far as one dynamic block (RFC 1951 3.2.7); one distance code (0: distance 1) */
static void write_block(rle_enc *e, int final) {
    bit_out *b = &e->b;
    /* four tables, so that runs of one symbol do not wait on their own increments */
    uint32_t f4[4][NLITLEN], freq[NLITLEN], code[NLITLEN];
    uint8_t len[NLITLEN];
    memset(f4, 0, sizeof f4);
    size_t i = 0;
    for (; i + 4 <= e->nt; i += 4)
        for (int k = 0; k < 4; k++)
            f4[k][e->sym[e->tok[i + (size_t)k]]]++;
    for (; i < e->nt; i++)
        f4[0][e->sym[e->tok[i]]]++;
    for (int s = 0; s < NLITLEN; s++)
        freq[s] = f4[0][s] + f4[1][s] + f4[2][s] + f4[3][s];
    freq[256] = 1;
    code_lengths(freq, NLITLEN, 15, len);
    canonical_codes(len, NLITLEN, code);
    int nlit = NLITLEN;
    while (nlit > 257 && !len[nlit - 1])
        nlit--;
    /* the code lengths (literal/length, then the one distance code's: 1), run-length coded with
     * the code-length alphabet: 16 repeats the last 3-6 times, 17 and 18 are 3-10 and 11-138
     * zeros */
    uint8_t all[NLITLEN + 1], cs[NLITLEN + 1], ce[NLITLEN + 1], cl[19];
    uint32_t cf[19] = {0}, cc[19];
    memcpy(all, len, (size_t)nlit);
    all[nlit] = 1;
    int na = nlit + 1, nc = 0;
    for (int j = 0; j < na;) {
        int v = all[j], r = 1;
        while (j + r < na && all[j + r] == v)
            r++;
        if (v == 0 && r >= 3) {
            int k = r > 138 ? 138 : r;
            cs[nc] = k >= 11 ? 18 : 17;
            ce[nc] = (uint8_t)(k >= 11 ? k - 11 : k - 3);
            j += k;
        } else if (v != 0 && r >= 4) {
            int k = r - 1 > 6 ? 6 : r - 1;
            cs[nc] = (uint8_t)v;
            ce[nc] = 0;
            cf[cs[nc++]]++;
            cs[nc] = 16;
            ce[nc] = (uint8_t)(k - 3);
            j += 1 + k;
        } else {
            cs[nc] = (uint8_t)v;
            ce[nc] = 0;
            j++;
        }
        cf[cs[nc++]]++;
    }
    int used = 0;
    for (int s = 0; s < 19; s++)
        used += cf[s] != 0;
    if (used < 2) /* inflate wants a complete code-length code: two codes at least */
        cf[cf[0] ? 1 : 0]++;
    code_lengths(cf, 19, 7, cl);
    canonical_codes(cl, 19, cc);
    static const uint8_t order[19] = {16, 17, 18, 0, 8,  7, 9,  6, 10, 5,
                                      11, 4,  12, 3, 13, 2, 14, 1, 15};
    static const uint8_t cextra[19] = {[16] = 2, [17] = 3, [18] = 7};
    int nclen = 19;
    while (nclen > 4 && !cl[order[nclen - 1]])
        nclen--;
    put_bits(b, (uint64_t) final | 4u, 3); /* BFINAL, BTYPE 2 (dynamic) */
    put_bits(b, (uint64_t)(nlit - 257) | ((uint64_t)(nclen - 4) << 10), 14); /* HDIST 0 */
    for (int s = 0; s < nclen; s++)
        put_bits(b, cl[order[s]], 3);
    for (int s = 0; s < nc; s++)
        put_bits(b, cc[cs[s]] | ((uint64_t)ce[s] << cl[cs[s]]), cl[cs[s]] + cextra[cs[s]]);
    /* every token as one field, from one table (no branch between literals and runs): a
     * literal's code, or a run's length symbol, its extra bits and distance code 0 (a 0 bit) */
    uint32_t tok_bits[256 + RUN_MAX + 1] = {0};
    uint8_t tok_n[256 + RUN_MAX + 1] = {0};
    for (int v = 0; v < 256; v++) {
        tok_bits[v] = code[v];
        tok_n[v] = len[v];
    }
    for (int l = RUN_MIN; l <= RUN_MAX; l++) {
        int s = e->sym[256 + l], x = s - 257;
        if (!len[s])
            continue;
        tok_bits[256 + l] = code[s] | ((uint32_t)(l - len_base[x]) << len[s]);
        tok_n[256 + l] = (uint8_t)(len[s] + len_extra[x] + 1);
    }
    for (size_t t = 0; t < e->nt; t++)
        put_bits(b, tok_bits[e->tok[t]], tok_n[e->tok[t]]);
    put_bits(b, code[256], len[256]);
    e->nt = 0;
}

/* first index from i on whose byte in flags (each 0 or 1) is `want`, eight at a time: flags
 * has such a byte at its end (a sentinel) and 8 readable bytes past it */
static size_t next_flag(const uint8_t *flags, size_t i, int want) {
    const uint64_t other = want ? 0 : 0x0101010101010101ull;
    for (;; i += 8) {
        uint64_t v;
        memcpy(&v, flags + i, 8);
        v ^= other;
        if (v)
            return i + ((size_t)__builtin_ctzll(v) >> 3);
    }
}

/* the zlib stream of img's filtered scanlines into e->b (room counted by the caller); row, dif,
 * same, start: scratch of n + 16, 4 w + 16, n + 16 and n + 16 bytes */
static void compress_rows(rle_enc *e, const rr_image *img, int bpp, uint8_t *row, uint8_t *dif,
                          uint8_t *same, uint8_t *start, uint8_t *out, uint8_t **end) {
    const size_t n = (size_t)img->w * (size_t)bpp + 1, n4 = 4 * (size_t)img->w;
    out[0] = 0x78; /* deflate, 32 KiB window; FLEVEL 0 (fastest), FCHECK */
    out[1] = 0x01;
    e->b.p = out + 2;
    uLong adler = adler32(0L, Z_NULL, 0); /* the zlib stream's Adler-32 (RFC 1950), zlib's */
    int last = -1;                        /* the stream's byte before (none yet) */
    memset(same + n, 0, 16); /* no repeat past the row: ends a run, and start's flags */
    memset(start + n, 0, 16);
    start[n] = 1; /* the sentinel: literals end at the row's end */
    for (int y = 0; y < img->h; y++) {
        const uint8_t *s = img->rgba + (size_t)y * (size_t)img->stride;
        /* Sub on the RGBA bytes (vectorised), then its RGB bytes packed four at a time (the
         * fourth overwritten by the next pixel's, the last one landing in the slack) */
        memcpy(dif, s, 4);
        for (size_t k = 4; k < n4; k++)
            dif[k] = (uint8_t)(s[k] - s[k - 4]);
        row[0] = 1;
        if (bpp == 4)
            memcpy(row + 1, dif, n4);
        else
            for (int x = 0; x < img->w; x++)
                memcpy(row + 1 + 3 * (size_t)x, dif + 4 * (size_t)x, 4);
        adler = adler32(adler, row, (uInt)n);
        /* a run starts where three bytes repeat the byte before: found by flags, not by a
         * branch on every byte */
        same[0] = (int)row[0] == last;
        for (size_t k = 1; k < n; k++)
            same[k] = row[k] == row[k - 1];
        for (size_t k = 0; k < n; k++)
            start[k] = same[k] & same[k + 1] & same[k + 2];
        uint16_t *tk = e->tok + e->nt;
        for (size_t i = 0; i < n;) {
            size_t j = next_flag(start, i, 1);
            for (; i < j; i++)
                *tk++ = row[i];
            if (i == n)
                break;
            size_t r = next_flag(same, i, 0) - i;
            if (r > RUN_MAX)
                r = RUN_MAX;
            *tk++ = (uint16_t)(256 + r);
            i += r;
        }
        last = row[n - 1];
        e->nt = (size_t)(tk - e->tok);
        if (e->nt >= BLOCK_TOKENS && y + 1 < img->h)
            write_block(e, 0);
    }
    write_block(e, 1);
    while (e->b.n > 0) {
        *e->b.p++ = (uint8_t)e->b.acc;
        e->b.acc >>= 8;
        e->b.n -= 8;
    }
    uint8_t *p = e->b.p;
    p[0] = (uint8_t)(adler >> 24);
    p[1] = (uint8_t)(adler >> 16);
    p[2] = (uint8_t)(adler >> 8);
    p[3] = (uint8_t)adler;
    *end = p + 4;
}

/* ---------------------------------------------------------------- the file */
static void be32(uint8_t *p, uint32_t v) {
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* a chunk whose type and data are at p (4 + n bytes), its length before them and CRC after */
static int write_chunk(FILE *f, uint8_t *p, size_t n, int *errnum) {
    uint8_t len[4], crc[4];
    be32(len, (uint32_t)n);
    be32(crc, (uint32_t)crc32(0L, p, (uInt)(4 + n)));
    errno = 0;
    if (fwrite(len, 1, 4, f) != 4 || fwrite(p, 1, 4 + n, f) != 4 + n || fwrite(crc, 1, 4, f) != 4) {
        *errnum = errno ? errno : EIO;
        return RR_EIO;
    }
    return RR_OK;
}

int rr_png_rle_write(FILE *f, const rr_image *img, int drop_alpha, int *errnum) {
    const int bpp = drop_alpha ? 3 : 4;
    const size_t n = (size_t)img->w * (size_t)bpp + 1, total = n * (size_t)img->h;
    /* at most 15 bits a byte (a literal; a run is 21 bits for 3 bytes or more), a block's header
     * under 520 bytes, a block at most every row; the chunk type before, the Adler-32 and 8
     * bytes of the bit writer's room after */
    const size_t cap = 4 + 2 + total / 8 * 15 + 15 + ((size_t)img->h + 1) * 520 + 4 + 8;
    rle_enc e;
    memset(&e, 0, sizeof e);
    e.tok = malloc((BLOCK_TOKENS + n) * sizeof e.tok[0]);
    uint8_t *row = calloc(4 * n + 4 * (size_t)img->w + 64, 1), *buf = malloc(cap);
    int st = RR_ENOMEM;
    if (e.tok && row && buf) {
        for (int t = 0; t < 256 + RUN_MAX + 1; t++) {
            int x = 28;
            while (t >= 256 + RUN_MIN && len_base[x] > t - 256)
                x--;
            e.sym[t] = (uint16_t)(t < 256 ? t : 257 + x);
        }
        uint8_t *end;
        uint8_t *dif = row + n + 16, *same = dif + 4 * (size_t)img->w + 16, *start = same + n + 16;
        compress_rows(&e, img, bpp, row, dif, same, start, buf + 4, &end);
        static const uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
        uint8_t ihdr[4 + 13] = {'I', 'H', 'D', 'R'}, iend[4] = {'I', 'E', 'N', 'D'};
        be32(ihdr + 4, (uint32_t)img->w);
        be32(ihdr + 8, (uint32_t)img->h);
        ihdr[12] = 8;                  /* bits per channel */
        ihdr[13] = drop_alpha ? 2 : 6; /* RGB, RGBA; compression, filter method, interlace 0 */
        memcpy(buf, "IDAT", 4);
        errno = 0;
        if (fwrite(sig, 1, 8, f) != 8) {
            *errnum = errno ? errno : EIO;
            st = RR_EIO;
        } else if ((st = write_chunk(f, ihdr, 13, errnum)) == RR_OK &&
                   (st = write_chunk(f, buf, (size_t)(end - buf) - 4, errnum)) == RR_OK) {
            st = write_chunk(f, iend, 0, errnum);
        }
    }
    free(e.tok);
    free(row);
    free(buf);
    return st;
}
