#!/bin/sh
# $IMUFREQ of the shell tests under `meson test --setup=valgrind` (tests/tap.sh sets it when
# IMUFREQ_VALGRIND=1): runs the real binary $IMUFREQ_BIN under valgrind memcheck. exec keeps
# the process id (the tests send it signals) and the binary's own exit status, stdout and
# stderr; valgrind writes only to a log of its own, one per run in $IMUFREQ_VG_LOGDIR,
# which tests/valgrind-logs.sh checks at the end of the test (done_testing): a memory
# error or a definite/indirect leak in any run fails the test, even one whose exit status
# the test ignores. With an error the status is also 99 (--error-exitcode).
# $IMUFREQ_VG_OPTS: extra valgrind options (tests/alloc_fail.sh passes
# --soname-synonyms=somalloc=nouserintercepts so that its LD_PRELOAD malloc stays in place).
log=$(mktemp "${IMUFREQ_VG_LOGDIR:?}/vg.XXXXXX") || exit 98
# Runs as another user (cli_faults.sh: setpriv nobody) must still write their log.
chmod 666 "$log"
# shellcheck disable=SC2086
exec valgrind --log-file="$log" --error-exitcode=99 --leak-check=full \
	--show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect \
	--vgdb=no ${IMUFREQ_VG_OPTS:-} "${IMUFREQ_BIN:?}" "$@"
