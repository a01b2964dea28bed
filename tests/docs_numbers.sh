#!/bin/sh
# The numbers README.md and imufreq(1) quote from runs of imufreq against the program
# (TAP from scripts/docs-numbers.sh --check: one check per quoted text or output block;
# those from the flights of ../shared skip when it is absent). A failure names the key,
# what the doc says and what the program gives; `scripts/docs-numbers.sh --update`
# rewrites the docs when the program is right.
if [ "${IMUFREQ_VALGRIND:-0}" = 1 ]; then
	# The same runs are in the other CLI tests; here only the numbers matter.
	echo "1..0 # SKIP numbers only, not run under valgrind"
	exit 0
fi
exec "$IMUFREQ_SRC/scripts/docs-numbers.sh" --check "$IMUFREQ"
