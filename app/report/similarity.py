"""Near-identical submissions: token fingerprints (winnowing, as MOSS does), a hint for a person to judge.

Each file becomes a stream of Python tokens with comments, blank lines and layout removed, every name written as
N, every number as 0 and every string as S, so that renaming, re-commenting and re-spacing change nothing. Runs of
K tokens are hashed and winnowed (the smallest hash of each window of W, which keeps every shared run of at least
K + W - 1 tokens). The template's own fingerprints are taken out first, so that two untouched templates, or two
files that only keep the template's lines, share nothing; so are those that half the class or more share (at
least five files: what everyone writes is the exercise, not a copy). A pair's score is the share of the smaller
file's remaining fingerprints that the other file also has.
"""

import hashlib
import io
import keyword
import tokenize

K = 12  # tokens in a run
W = 8  # runs in a winnowing window
THRESHOLD = 0.6  # pairs at or above this share are listed
COMMON_MIN = 5  # a fingerprint in this many files, and in half the class, is what everyone writes
MIN_PRINTS = 8  # files with fewer fingerprints of their own (beyond the template) are not compared

SKIP = {tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE, tokenize.INDENT, tokenize.DEDENT, tokenize.ENCODING}


def tokens(source):
    """The normalised token stream of `source` (an unreadable file gives what could be read)."""
    out = []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(source).readline):
            if tok.type in SKIP or tok.type == tokenize.ENDMARKER:
                continue
            if tok.type == tokenize.NAME:
                out.append(tok.string if keyword.iskeyword(tok.string) else "N")
            elif tok.type == tokenize.NUMBER:
                out.append("0")
            elif tok.type == tokenize.STRING:
                out.append("S")
            else:
                out.append(tok.string)
    except (tokenize.TokenError, IndentationError, SyntaxError):
        pass
    return out


def fingerprints(source):
    """The winnowed hashes of `source`'s runs of K tokens."""
    toks = tokens(source)
    hashes = [
        int.from_bytes(hashlib.blake2b(" ".join(toks[i : i + K]).encode(), digest_size=8).digest(), "big")
        for i in range(len(toks) - K + 1)
    ]
    if len(hashes) <= W:
        return set(hashes)
    return {min(hashes[i : i + W]) for i in range(len(hashes) - W + 1)}


def similar_pairs(sources, template=""):
    """[(score, name_a, name_b)] of the pairs at or above THRESHOLD, highest first. `sources`: {name: text}."""
    base = fingerprints(template) if template else set()
    prints = {name: fingerprints(text) - base for name, text in sources.items()}
    counts = {}
    for p in prints.values():
        for h in p:
            counts[h] = counts.get(h, 0) + 1
    common = {h for h, n in counts.items() if n >= max(COMMON_MIN, len(prints) / 2)}
    prints = {name: p - common for name, p in prints.items()}
    names = sorted(n for n, p in prints.items() if len(p) >= MIN_PRINTS)
    pairs = []
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            shared = len(prints[a] & prints[b])
            score = shared / min(len(prints[a]), len(prints[b]))
            if score >= THRESHOLD:
                pairs.append((round(score, 3), a, b))
    return sorted(pairs, key=lambda p: (-p[0], p[1], p[2]))
