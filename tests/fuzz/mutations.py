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


def _edit(data: bytes, at: int, cut: int, piece: bytes) -> bytes:
    at %= len(data) + 1
    return data[:at] + piece + data[at + cut:]


def mutated(valid: bytes, tokens: list[bytes], max_edits: int = 4) -> st.SearchStrategy[bytes]:
    """``valid`` with 1..``max_edits`` edits: at a drawn offset, cut 0-8 bytes and insert a
    syntax token, a hostile piece or 0-4 random bytes; sometimes truncated at the end."""
    piece = st.sampled_from(tokens) | st.sampled_from(HOSTILE) | st.binary(max_size=4)
    edit = st.tuples(st.integers(0, max(len(valid), 1) * 4), st.integers(0, 8), piece)

    def apply(args: tuple[list[tuple[int, int, bytes]], int | None]) -> bytes:
        edits, end = args
        data = valid
        for at, cut, insert in edits:
            data = _edit(data, at, cut, insert)
        return data if end is None else data[: end % (len(data) + 1)]

    return st.tuples(st.lists(edit, min_size=1, max_size=max_edits),
                     st.none() | st.none() | st.integers(0, 2**20)).map(apply)


def soup(tokens: list[bytes], max_size: int = 120) -> st.SearchStrategy[bytes]:
    """Up to ``max_size`` syntax tokens end to end: text that looks like the format."""
    return st.lists(st.sampled_from(tokens), max_size=max_size).map(b"".join)


def arbitrary(max_size: int = 400) -> st.SearchStrategy[bytes]:
    """Any bytes, and any text as UTF-8 (with lone surrogates kept)."""
    text = st.text(max_size=max_size // 2).map(lambda s: s.encode("utf-8", "surrogatepass"))
    return st.binary(max_size=max_size) | text


def split_tokens(text: str) -> list[bytes]:
    """The characters and words of a valid file, as tokens for :func:`soup` and :func:`mutated`."""
    words = {w.encode() for w in text.replace(",", " ").replace(":", " ").split()[:200]}
    chars = {c.encode("utf-8", "surrogatepass") for c in set(text)}
    return sorted(words | chars | {b"\n", b" "})
