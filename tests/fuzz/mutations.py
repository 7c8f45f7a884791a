"""Strategies that make hostile files from a valid one: byte edits, token soup, plain bytes.

Every reader's fuzz targets (:mod:`tests.fuzz.targets`) draw their inputs from these three
shapes, so each reader sees inputs that get past its first check (a valid file with a few edits),
inputs made of the characters its syntax cares about, and anything at all.
"""

from __future__ import annotations

from hypothesis import strategies as st

#: Pieces that break most text formats in an interesting way (numbers too long, nesting too
#: deep, non-finite values, control characters, byte-order marks, other scripts' digits).
HOSTILE = [b"", b"\x00", b"\xff", b"\xef\xbb\xbf", b"\r", b"\n", b"\t", b" ", b"-", b"1e999",
           b"nan", b"-inf", b"NaN", b"9" * 80, b"7" * 5000, b"[" * 2000, b"{" * 2000, b"1_0",
           "\u0663".encode(), "\ud800".encode("utf-8", "surrogatepass"), b"\x1b", b"null",
           b"true", b"-0", b"0", b"2147483648", b"18446744073709551616", b"1e-320"]


def apply_edits(valid: bytes, program: bytes, tokens: list[bytes], max_edits: int = 4) -> bytes:
    """``valid`` edited as ``program`` says (its bytes are the edits, so hypothesis draws one
    byte string per input, which is several times cheaper than drawing each edit).

    Byte 0: the number of edits (1..``max_edits``) and whether to truncate the result; then per
    edit 4 bytes: offset (2 bytes, scaled to the data's length), bytes cut (0-8), and what to
    insert: a syntax token, a hostile piece, or the next 0-3 bytes of the program as they are.
    """
    if not program:
        return valid
    n_edits, truncate = program[0] % max_edits + 1, program[0] >= 0xF0
    data, pos = valid, 1
    for _ in range(n_edits):
        at, cut, what = program[pos:pos + 2], program[pos + 2:pos + 3], program[pos + 3:pos + 4]
        pos += 4
        offset = int.from_bytes(at.ljust(2, b"\0"), "big") * (len(data) + 1) >> 16
        choice = what[0] if what else 0
        if choice < 128:
            piece = tokens[choice % len(tokens)]
        elif choice < 224:
            piece = HOSTILE[choice % len(HOSTILE)]
        else:
            piece, pos = program[pos:pos + choice % 4], pos + choice % 4
        data = data[:offset] + piece + data[offset + (cut[0] % 9 if cut else 0):]
    if truncate:
        data = data[: int.from_bytes(program[-2:], "big") * (len(data) + 1) >> 16]
    return data


def mutated(valid: bytes, tokens: list[bytes], max_edits: int = 4) -> st.SearchStrategy[bytes]:
    """``valid`` with 1..``max_edits`` edits (:func:`apply_edits`): at an offset, cut 0-8 bytes
    and insert a syntax token, a hostile piece or 0-3 random bytes; sometimes truncated."""
    return st.binary(min_size=1, max_size=4 * max_edits + 8).map(
        lambda program: apply_edits(valid, program, tokens, max_edits))


def soup(tokens: list[bytes], max_size: int = 120) -> st.SearchStrategy[bytes]:
    """Up to ``max_size`` syntax tokens end to end (one drawn byte each): text that looks like
    the format."""
    return st.binary(max_size=max_size).map(
        lambda picks: b"".join(tokens[b % len(tokens)] for b in picks))


def arbitrary(max_size: int = 400) -> st.SearchStrategy[bytes]:
    """Any bytes, and any text as UTF-8 (with lone surrogates kept)."""
    text = st.text(max_size=max_size // 2).map(lambda s: s.encode("utf-8", "surrogatepass"))
    return st.binary(max_size=max_size) | text


def split_tokens(text: str) -> list[bytes]:
    """The characters and words of a valid file, as tokens for :func:`soup` and :func:`mutated`."""
    words = {w.encode() for w in text.replace(",", " ").replace(":", " ").split()[:200]}
    chars = {c.encode("utf-8", "surrogatepass") for c in set(text)}
    return sorted(words | chars | {b"\n", b" "})
