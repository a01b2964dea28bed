#!/bin/sh
# Test wrapper of `meson test --setup=valgrind`: runs a test program under valgrind
# (memory errors and definite/indirect leaks fail it with status 99). Shell and Python
# test drivers are run directly (the shells themselves leak by design); their imufreq
# runs go through tests/valgrind-imufreq.sh when IMUFREQ_VALGRIND=1 (tests/tap.sh,
# tests/check_man_help.py).
case "$(basename "$1")" in
sh | dash | bash | python3* | python) exec "$@" ;;
esac
exec valgrind -q --error-exitcode=99 --leak-check=full \
	--errors-for-leak-kinds=definite,indirect "$@"
