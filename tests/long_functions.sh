#!/bin/sh
# Functions that fit on a screen (issue 14, STYLE.md): no function in src/ longer than
# LIMIT lines, as scripts/long-functions.py counts them (body lines between a '{' and a
# '}' at column 0). On failure the functions it lists are shown as TAP comments.
. "$IMUFREQ_SRC/tests/tap.sh"
# The limit of COMMON.md and issue 14's "Done when".
LIMIT=120
python3 "$IMUFREQ_SRC/scripts/long-functions.py" "$LIMIT" "$IMUFREQ_SRC/src" >"$T/long" 2>&1
s=$?
[ "$s" -eq 0 ] && [ ! -s "$T/long" ]
ok $? "no function in src/ over $LIMIT lines"
sed 's/^/# /' "$T/long"
done_testing
