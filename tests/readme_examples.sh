#!/bin/sh
# The shell examples of README.md run as written (TAP). Every ```sh block carries a mark
# on the line before it:
#   <!-- example: run -->       run each command in a scratch directory
#   <!-- example: quickstart --> the Quick start: its scripts exist, and its imufreq
#                                 command (the main job) runs on the bundled sample
#   <!-- example: skip WHY -->  not run (WHY says why: a fuzzer build, minutes of work)
# A ```sh block without a mark fails, so that a new example is run or skipped knowingly.
# The scratch directory has samples/, tests/data/, docs/ and build/src/imufreq of this
# tree, `imufreq` on PATH, and the files the examples name: flight.csv and rocket.json
# (the bundled paper flight and rocket) and, when ../shared is present, the flights'
# files by their own names, my-rocket.json and openrocket-export.csv (PSAS Launch 12's
# rocket file and OpenRocket export). A command that names a file absent here is skipped
# without ../shared (a flight), and fails with it. Each command must exit 0 and write the
# files it names (-o, --csv, --angles, --truth, --plot, convert's output, a > redirection),
# non-empty.
. "$IMUFREQ_SRC/tests/tap.sh"
if [ "${IMUFREQ_VALGRIND:-0}" = 1 ]; then
	skip_all "the same commands run under valgrind in the other CLI tests"
fi
S=$IMUFREQ_SRC
W=$T/w
mkdir -p "$W/bin" "$W/build/src" "$W/docs" "$W/tests"
ln -s "$IMUFREQ" "$W/bin/imufreq"
ln -s "$IMUFREQ" "$W/build/src/imufreq"
ln -s "$S/samples" "$W/samples"
ln -s "$S/tests/data" "$W/tests/data"
ln -s "$S/scripts" "$W/scripts"
cp "$S/samples/paper-flight.csv" "$W/flight.csv"
cp "$S/samples/paper-rocket.json" "$W/rocket.json"
FL=$IMUFREQ_SHARED/flights
if [ -d "$FL" ]; then
	for f in "$FL"/*/*; do
		b=$(basename "$f")
		# a name two flights share (README.md) is ambiguous: left out
		[ "$(ls "$FL"/*/"$b" | wc -l)" -eq 1 ] && ln -s "$f" "$W/$b"
	done
	ln -s "$S/tests/data/psas-l12-rocket.json" "$W/my-rocket.json"
	ln -s "$FL/psas_l12_2015/Launch-12_openrocket_sim.csv" "$W/openrocket-export.csv"
fi

# One line per command, fields split by US (\037, not white space: empty fields stay):
# LINE, MARK, COMMAND, OUTPUTS, ABSENT: LINE of
# README.md, continuation lines joined, trailing "# comments" dropped; OUTPUTS the files
# it writes; ABSENT the inputs it names that the scratch directory lacks (counting the
# outputs of the commands before it that will run).
python3 - "$S/README.md" "$W" >"$T/examples" <<'PY'
import os, re, shlex, sys
lines = open(sys.argv[1], encoding="utf-8").read().split("\n")
W = sys.argv[2]
OPT_OUT = ("-o", "--csv", "--angles", "--truth", "--plot", ">")
OPT_ARG = ("--layout", "--map", "--unit", "--axes", "--mount", "--gap-factor", "--rocket",
           "--trajectory", "-t", "--sensor", "--seed", "--rate", "--impulse", "--window",
           "--min-snr", "--mach", "--cg", "--roll-rate")
made = set()

def outputs(t):
    outs = [t[i + 1] for i, a in enumerate(t[:-1]) if a in OPT_OUT and t[i + 1] != "-"]
    if len(t) > 2 and t[0].endswith("imufreq") and t[1] == "convert" and "|" not in t:
        pos = [a for k, a in enumerate(t[2:], 2) if not a.startswith("-") and t[k - 1] not in OPT_ARG]
        if len(pos) >= 2 and pos[-1] != "-":
            outs.append(pos[-1])
    return outs

def emit(line, mark, cmd):
    cmd = re.sub(r"\s+", " ", cmd).strip()
    t = shlex.split(cmd)
    outs = outputs(t)
    absent = [a for a in t if re.search(r"\.(csv|json|log|imfb|tsv)$", a) and a not in outs
              and a not in made and not os.path.exists(os.path.join(W, a))]
    if mark == "run" and not absent:
        made.update(outs)
    print("\037".join((str(line), mark, cmd, " ".join(outs), " ".join(absent))))

i = 0
while i < len(lines):
    if lines[i].strip() == "```sh":
        m = re.match(r"<!-- example: (\w+)(.*?)-->", lines[i - 1] if i else "")
        mark = (m.group(1) + m.group(2).rstrip()) if m else "unmarked"
        j, cmd, start = i + 1, "", i + 2
        while not lines[j].startswith("```"):
            text = re.sub(r"\s+#\s.*$", "", lines[j]).rstrip()
            if not cmd:
                start = j + 1
            if text.endswith("\\"):
                cmd += text[:-1] + " "
            else:
                cmd += text
                if cmd.strip():
                    emit(start, mark, cmd)
                cmd = ""
            j += 1
        if j == i + 1:
            print("\037".join((str(i + 1), mark, "", "", "")))
        i = j
    i += 1
PY
ok $? "README.md's sh blocks extracted"

US=$(printf '\037')
while IFS=$US read -r line mark cmd outs miss; do
	case $mark in
	unmarked)
		ok 1 "README.md:$line: a sh block without <!-- example: ... --> mark"
		continue ;;
	skip*)
		echo "ok $((n + 1)) - README.md:$line: $cmd # SKIP ${mark#skip }"
		n=$((n + 1))
		continue ;;
	quickstart)
		case $cmd in
		*"&&"*)
			for s in $(printf '%s\n' "$cmd" | tr '&' '\n' | grep -o 'scripts/[A-Za-z0-9_.-]*'); do
				[ -x "$S/$s" ]; ok $? "README.md:$line: quick start: $s exists"
			done
			cmd=$(printf '%s\n' "$cmd" | sed 's/.*&& *//')
			;;
		"meson test -C build")
			echo "ok $((n + 1)) - README.md:$line: $cmd # SKIP this is that suite"
			n=$((n + 1))
			continue ;;
		esac ;;
	esac
	if [ -n "$miss" ] && [ -d "$FL" ]; then
		ok 1 "README.md:$line: $cmd (names files that exist nowhere here: $miss)"
		continue
	elif [ -n "$miss" ]; then
		echo "ok $((n + 1)) - README.md:$line: $cmd # SKIP needs $miss (../shared)"
		n=$((n + 1))
		continue
	fi
	(cd "$W" && PATH="$W/bin:$PATH" sh -c "$cmd") >"$T/out" 2>&1 </dev/null
	s=$?
	if [ $s -eq 0 ]; then
		for o in $outs; do
			[ -s "$W/$o" ] || { s=1; echo "# $o not written" >>"$T/out"; }
		done
	fi
	ok $s "README.md:$line: $cmd"
	[ $s -eq 0 ] || tail -n 5 "$T/out" | sed 's/^/# /'
	if [ "$mark" = quickstart ]; then
		# What the Quick start says the main job prints.
		for what in '^events ' '^peak alpha ' '^track ' '^damped fit after '; do
			grep -q "$what" "$T/out"; ok $? "README.md:$line: quick start: the summary has '$what'"
		done
	fi
done <"$T/examples"
done_testing
