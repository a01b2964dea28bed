#!/bin/sh
# fuzz/run.sh writes its table to a campaign file (issue 19, item 12), TAP. A stand-in
# "fuzzer" prints what libFuzzer prints at the end of a run, so that no fuzzing build is
# needed: the table must carry the commit, the date, the limits and, per target, the
# executions, coverage, corpus and crashes; a target that exits with an error counts as
# a crash and fails the campaign.
. "$IMUFREQ_SRC/tests/tap.sh"
mkdir -p "$T/build/fuzz"
cat >"$T/build/fuzz/fuzz_calm" <<'SH'
#!/bin/sh
echo "#1234567	DONE   cov: 321 ft: 654 corp: 7/1Kb exec/s: 99 rss: 42Mb"
echo "stat::number_of_executed_units: 1234567"
echo "stat::peak_rss_mb:              42"
SH
cat >"$T/build/fuzz/fuzz_broken" <<'SH'
#!/bin/sh
echo "#10	pulse  cov: 5 ft: 6 corp: 1/1b"
echo "stat::number_of_executed_units: 10"
exit 1
SH
chmod +x "$T/build/fuzz/fuzz_calm" "$T/build/fuzz/fuzz_broken"
FUZZ_WORK="$T/work" FUZZ_CAMPAIGN="$T/CAMPAIGN.md" FUZZ_RUNS=1234567 \
	sh "$IMUFREQ_SRC/fuzz/run.sh" "$T/build" 1 calm >"$T/out" 2>&1
ok $? "run.sh over a calm target: exit 0"
C="$T/CAMPAIGN.md"
grep -q '^- commit: [0-9a-f]\{40\}\|^- commit: unknown' "$C"; ok $? "the campaign names the commit"
grep -q "^- date: [0-9]\{4\}-[0-9][0-9]-[0-9][0-9] [0-9:]* UTC" "$C"; ok $? "and the date"
grep -q "^- limits: 1 s per target, at most 1234567 executions" "$C"; ok $? "and the limits"
grep -q '^| calm | 1234567 | [0-9]* | [0-9?]* | 321 | 654 | [0-9]* | 42 | 0 |$' "$C"
ok $? "one row per target: executions, coverage, corpus, rss, crashes ($(grep '^| calm' "$C"))"
FUZZ_WORK="$T/work" FUZZ_CAMPAIGN="$T/CAMPAIGN.md" \
	sh "$IMUFREQ_SRC/fuzz/run.sh" "$T/build" 1 calm broken >"$T/out" 2>&1
[ $? -ne 0 ]; ok $? "a target that fails: run.sh fails"
grep -q '^| broken | 10 | [0-9]* | [0-9?]* | 5 | 6 | [0-9]* | ? | 1 |$' "$C"
ok $? "  ... and its row counts one crash ($(grep '^| broken' "$C"))"
grep -q '^- crashes in total: 1$' "$C"; ok $? "  ... in the total too"
FUZZ_WORK="$T/work" FUZZ_CAMPAIGN=- sh "$IMUFREQ_SRC/fuzz/run.sh" "$T/build" 1 calm >"$T/out" 2>&1
! grep -q 'campaign table written' "$T/out"; ok $? "FUZZ_CAMPAIGN=- writes no table"
done_testing
