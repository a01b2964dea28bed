#!/bin/sh
# valgrind-logs.sh DIR: checks the logs that tests/valgrind-imufreq.sh left in DIR (one
# per imufreq run). A log is clean when it ends in valgrind's "ERROR SUMMARY: 0 errors"
# (a run killed by SIGKILL or that valgrind could not start has no summary: not clean).
# Prints, for each of the first 5 unclean logs, 40 lines from its command as TAP comments
# ("# "), then a last line with the number of runs; exit status 0 when every log is clean, 1 otherwise.
dir=$1
runs=0 bad=0
for f in "$dir"/vg.*; do
	[ -e "$f" ] || continue
	runs=$((runs + 1))
	if ! grep -q 'ERROR SUMMARY: 0 errors' "$f"; then
		bad=$((bad + 1))
		if [ ! -s "$f" ]; then
			[ $bad -le 5 ] && echo "# an empty valgrind log: valgrind did not start (binary missing or rebuilt?)"
		elif [ $bad -le 5 ]; then
			echo "# valgrind log of a run with errors ($(grep -m1 'Command:' "$f" | sed 's/^==[0-9]*== //')):"
			sed -n '/Command:/,$p' "$f" | head -n 40 | sed 's/^/# /'
		fi
	fi
done
echo "$runs runs, $bad with errors or leaks"
[ $bad -eq 0 ]
