"""The scripts' command lines, parsed by argparse before any work: each script's usage is a list of words (a
method, `f64`, `size=N`, ...), and a word it does not know exits 2 with the usage instead of being ignored."""

import argparse
import re


def words(doc, pattern=None, metavar="WORD", most=None):
    """The words of sys.argv[1:], each matching `pattern` (a regular expression, whole; None: the script takes
    none), at most `most` of them; the script's docstring is its --help."""
    parser = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    if pattern is None:
        parser.parse_args()
        return []

    def word(text):
        if not re.fullmatch(pattern, text):
            raise argparse.ArgumentTypeError(f"{text!r} is not allowed; allowed: {metavar}")
        return text

    parser.add_argument("words", nargs="*", type=word, metavar=metavar)
    found = parser.parse_args().words
    if most is not None and len(found) > most:
        parser.error(f"at most {most} of {metavar}, got {len(found)}")
    return found


def either(names):
    """A pattern for any of `names`, as written."""
    return "|".join(re.escape(n) for n in names)
