# alloc_fail_lib.sh: the allocation-failure check shared by tests/alloc_fail*.sh. Source it
# after tests/tap.sh with LIB set to the failmalloc library (tests/failmalloc.c).
#
# check NAME WANT OUT COMMAND...: run COMMAND with the n-th malloc/calloc/realloc failing,
# for n over the allocations the run makes. Each run must end cleanly: exit 0 with OUT
# equal to WANT (an allocation whose failure libc absorbs, such as a stdio buffer), or
# exit 1 with an "imufreq: error: " message that does not blame the (valid) input, and no
# OUT (unless OUT is $T/stdout); never a crash, an abort or another status.
# Environment of one check (reset after it):
#   RUNS=k  try about k failure points spread evenly over the run (every s-th allocation;
#           an analysis makes thousands, each run takes a fraction of a second);
#           IMUFREQ_ALLOC_FULL=1 tries every one
#   TAIL=k  also try each of the last k allocations, where a report is built and written
#           (the part a sparse RUNS would skip over)
#   TODO=why  a known failure of another module: reported as TAP TODO, not counted

# valgrind must leave our malloc in place (nouserintercepts); failmalloc acts only in
# the program named imufreq, not in the wrapper's shell or valgrind's launcher.
IMUFREQ_VG_OPTS=--soname-synonyms=somalloc=nouserintercepts
export IMUFREQ_VG_OPTS

# One run with allocation $1 failing; bad=bad+1 with a TAP comment when it ends wrongly.
check_one() {
	i=$1
	shift
	rm -f "$out"
	LD_PRELOAD="$LIB" IMUFREQ_FAIL_AT=$i "$@" >"$T/stdout" 2>"$T/stderr"
	st=$?
	if [ $st -eq 0 ]; then
		cmp -s "$out" "$want" || { bad=$((bad + 1)); echo "# n=$i: exit 0 but wrong output"; }
	elif [ $st -eq 1 ]; then
		grep -q '^imufreq: error: ' "$T/stderr" ||
			{ bad=$((bad + 1)); echo "# n=$i: exit 1 without a message"; }
		# The inputs are valid: out of memory must not be blamed on them.
		grep -qi 'syntax error\|not valid JSON' "$T/stderr" &&
			{ bad=$((bad + 1)); echo "# n=$i: out of memory as bad input: $(head -c 200 "$T/stderr")"; }
		[ "$out" != "$T/stdout" ] && [ -e "$out" ] &&
			{ bad=$((bad + 1)); echo "# n=$i: exit 1 left $out"; }
	else
		bad=$((bad + 1))
		echo "# n=$i: exit $st: $(head -c 300 "$T/stderr")"
	fi
}

check() {
	name=$1 want=$2 out=$3
	shift 3
	rm -f "$T/count"
	LD_PRELOAD=$LIB IMUFREQ_MALLOC_COUNT=$T/count "$@" >/dev/null 2>&1
	total=$(cat "$T/count" 2>/dev/null || echo 0)
	[ "$total" -gt 0 ]; ok $? "$name: $total allocations counted"
	bad=0
	step=1
	if [ "${RUNS:-0}" -gt 0 ] && [ "${IMUFREQ_ALLOC_FULL:-0}" != 1 ]; then
		step=$(((total + RUNS - 1) / RUNS))
	fi
	tail_from=$((total - ${TAIL:-0} + 1))
	tried=0
	i=1
	while [ "$i" -le "$total" ] && [ $bad -le 5 ]; do
		tried=$((tried + 1))
		check_one "$i" "$@"
		# Every step-th allocation, then each one of the tail.
		if [ "$i" -ge "$tail_from" ]; then
			i=$((i + 1))
		else
			i=$((i + step))
			[ "$i" -gt "$tail_from" ] && i=$tail_from
		fi
	done
	what="each of $total allocation failures ends cleanly"
	[ "$step" -gt 1 ] && what="$tried of $total allocation failures (every ${step}th${TAIL:+, and the last $TAIL}) end cleanly"
	if [ -n "${TODO:-}" ] && [ $bad -ne 0 ]; then
		n=$((n + 1))
		echo "not ok $n - $name: $what # TODO $TODO"
	else
		[ $bad -eq 0 ]; ok $? "$name: $what"
	fi
	TODO= RUNS= TAIL=
}
