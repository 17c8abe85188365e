# bench-lib.sh: the measuring helpers of scripts/bench and its fragments (scripts/bench.d/),
# sourced, never run. Needs BENCH_DIR.
#   measure NAME CMD...   runs CMD (stdout discarded), prints wall, CPU (user+sys), peak memory,
#                         and appends "NAME wall cpu maxrss_kb" to $BENCH_DIR/times.txt;
#                         with BENCH_REPEAT=N the fastest of N runs
#   ratio A B LABEL TARGET  prints A/B for wall, CPU and memory from times.txt
#   bench_exe NAME          sets REPLY to the bench program NAME ($SCANPATH_BIN/bench/NAME or
#                           $SCANPATH_BIN/NAME), "" when it is not built
#   bench_tag N             sets REPLY to the size tag of N points (1m, 200k)
#   bench_mesh TAG          sets REPLY to scan2mesh's mesh of $BENCH_DIR/scan-TAG.xyz (made once,
#                           $BENCH_DIR/aabb-mesh-TAG.ply), "" when the scan is missing
: "${BENCH_DIR:?bench-lib.sh needs BENCH_DIR}"
touch "$BENCH_DIR/times.txt"

measure() {
    local name=$1; shift
    local t="$BENCH_DIR/.time.$$"
    local wall user sys rss k w u s r
    # BENCH_REPEAT=N: run N times and keep the fastest (wall) run: a shared VM's noise is
    # one-sided (other work only slows a run down).
    for ((k = 0; k < ${BENCH_REPEAT:-1}; ++k)); do
        /usr/bin/time -f '%e %U %S %M' -o "$t" "$@" > /dev/null
        read -r w u s r < "$t"
        if [ "$k" = 0 ] || awk -v a="$w" -v b="$wall" 'BEGIN{exit !(a < b)}'; then
            wall=$w user=$u sys=$s rss=$r
        fi
    done
    rm -f "$t"
    local cpu
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN{printf "%.2f", u+s}')
    printf '%-34s wall %7.2f s   cpu %7.2f s   peak %8.1f MB\n' "$name" "$wall" "$cpu" "$(awk -v r="$rss" 'BEGIN{print r/1024}')"
    echo "$name $wall $cpu $rss" >> "$BENCH_DIR/times.txt"
}

ratio() {
    awk -v a="$1" -v b="$2" -v label="$3" -v target="$4" '
        $1==a {aw=$2; ac=$3; am=$4} $1==b {bw=$2; bc=$3; bm=$4}
        END { if (bw>0 && bc>0 && bm>0)
              printf "  ratio %-40s wall %.2fx  cpu %.2fx  memory %.2fx   (target %s)\n", label, aw/bw, ac/bc, am/bm, target }' \
        "$BENCH_DIR/times.txt"
}

bench_exe() {
    REPLY=""
    local c
    for c in "$SCANPATH_BIN/bench/$1" "$SCANPATH_BIN/$1"; do [ -x "$c" ] && { REPLY=$c; return; }; done
}

bench_tag() {
    REPLY=$(($1 / 1000000))m
    [ "$1" -lt 1000000 ] && REPLY=$(($1 / 1000))k
    return 0
}

bench_mesh() {
    local scan="$BENCH_DIR/scan-$1.xyz"
    REPLY=""
    [ -s "$scan" ] || return 0
    REPLY="$BENCH_DIR/aabb-mesh-$1.ply"
    [ -s "$REPLY" ] || "$(dirname "${BASH_SOURCE[0]}")/scan2mesh" "$scan" -o "$REPLY"
}
