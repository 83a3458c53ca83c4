"""Numbers in requests: digits ("1,500", "2.5k"), words ("seven thousand nine hundred",
"a dozen"), ordinals ("3rd", "fifth"), and the regular expressions that find them.

Everything here works on the normalised text of :mod:`tripsmt.planner.extract.text`
(lower case, ASCII dashes), so that spans line up with the original request.
"""

from __future__ import annotations

import re

UNITS = {
    "zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
    "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14,
    "fifteen": 15, "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19,
}
TENS = {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90}
SCALES = {"hundred": 100, "thousand": 1000}
OTHER = {"a dozen": 12, "dozen": 12, "a single": 1, "single": 1}

ORDINAL_WORDS = {
    "first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
    "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12, "thirteenth": 13,
    "fourteenth": 14, "fifteenth": 15, "sixteenth": 16, "seventeenth": 17, "eighteenth": 18,
    "nineteenth": 19, "twentieth": 20, "thirtieth": 30,
}

_WORD = "|".join(sorted([*UNITS, *TENS, *SCALES], key=len, reverse=True))
#: a number in words: "seven thousand nine hundred", "twenty-one", "one thousand two hundred"
WORDNUM = rf"(?:(?:{_WORD})(?:(?:[\s-]+|[\s-]+and[\s-]+)(?:{_WORD}))*)"
#: a number in digits: "1,500", "2.5", "12"
DIGITS = r"(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?"
#: either
NUMBER = rf"(?:{DIGITS}|\b{WORDNUM}\b|\ba dozen\b)"
#: an amount of money in digits, in the formats people write: "1,500", "1,250.50", "1500", European
#: "1.500" / "2.000" / "1.250,00" (a dot before every three digits), and a decimal comma before a thousands
#: word ("1,5k")
AMOUNT_DIGITS = (r"(?:\d{1,3}(?:\.\d{3})+(?:,\d{1,2})?(?!\.?\d)|\d{1,3}(?:,\d{3})+(?:\.\d{1,2})?(?!,?\d)"
                 r"|\d+,\d{1,2}(?=\s?(?:k|grand|thousand)\b)|\d+(?:\.\d+)?)")

_ORD_TENS = "twenty|thirty"
_ORD_WORD = "|".join(sorted(ORDINAL_WORDS, key=len, reverse=True))
#: a day of the month: "3", "3rd", "03", "twenty-first", "fifth"
ORDINAL = rf"(?:\d{{1,2}}(?:st|nd|rd|th)?|(?:(?:{_ORD_TENS})[\s-])?(?:{_ORD_WORD}))"


def words_to_int(text: str) -> int | None:
    """ "seven thousand nine hundred" -> 7900; "twenty-one" -> 21; None if not a number in words.

    The words are read by text2num (a maintained number-words parser), which also refuses a
    sequence that is no number ("five two"); "a dozen" and "a single" are this module's own.
    """
    from text_to_num import text2num

    text = re.sub(r"\s+", " ", text.strip().lower())
    if text in OTHER:
        return OTHER[text]
    if not text or not re.fullmatch(r"[a-z -]+", text):
        return None
    try:
        return int(text2num(text, "en"))
    except ValueError:
        return None


def parse_number(text: str) -> float | None:
    """A number in digits or words ("1,500", "2.5", "five", "a dozen"); None if it is not one."""
    text = text.strip().lower()
    if re.fullmatch(DIGITS, text):
        return float(text.replace(",", ""))
    value = words_to_int(text)
    return float(value) if value is not None else None


def parse_amount(text: str) -> float | None:
    """An amount as people write it (see ``AMOUNT_DIGITS``): "1.500" -> 1500, "1.250,00" -> 1250, "1,5" (before
    a thousands word) -> 1.5, "1,250.50" -> 1250.5; words as :func:`parse_number`."""
    text = text.strip().lower()
    if re.fullmatch(r"\d{1,3}(?:\.\d{3})+(?:,\d{1,2})?", text):
        return float(text.replace(".", "").replace(",", "."))
    if re.fullmatch(r"\d+,\d{1,2}", text):
        return float(text.replace(",", "."))
    return parse_number(text)


def parse_int(text: str) -> int | None:
    value = parse_number(text)
    return int(value) if value is not None and float(value).is_integer() else None


def parse_ordinal(text: str) -> int | None:
    """ "3rd" -> 3, "03" -> 3, "fifth" -> 5, "twenty-first" -> 21."""
    text = text.strip().lower()
    m = re.fullmatch(r"(\d{1,2})(?:st|nd|rd|th)?", text)
    if m:
        return int(m.group(1))
    parts = re.split(r"[\s-]+", text)
    if len(parts) == 1:
        return ORDINAL_WORDS.get(parts[0])
    if len(parts) == 2 and parts[0] in TENS and parts[1] in ORDINAL_WORDS:
        return TENS[parts[0]] + ORDINAL_WORDS[parts[1]]
    return None
