#!/bin/bash
# scan.sh N J B SEED: analyze --json, print per m: max_rel_diff, tolerance, points; and CPU
f=scratch/g_$1_$2_$3_$4.toml
python3 scratch/gen.py $1 $2 $3 $4 > $f
/usr/bin/time -f "%U" -o scratch/time.txt target/release/redimu analyze $f --json > scratch/o.json 2>scratch/e.txt
rc=$?
python3 - "$rc" "$(cat scratch/time.txt | tail -1)" "$f" <<'PY'
import json,sys
rc,t,f=sys.argv[1:]
try:
  d=json.load(open('scratch/o.json'))
  rows=[(r['m'],r['float_check']) for r in d['accuracy']['by_failures'] if r.get('float_check')]
  s=' '.join(f"m{m}:{fc['max_rel_diff']:.1e}/{fc['tolerance']:.1e}/{fc['points']}" for m,fc in rows)
except Exception as e:
  s='no json '+open('scratch/e.txt').read()[:200]
print(f, 'rc',rc, t+'s', s)
PY
