# Shared by dmsolve.bats and dmsolve-nurbs.bats: load with
# "load dmsolve-helpers" (after bats-helpers, for max_within).
#
# constraint_check OUT TOL: each point/deriv record of OUT (dmsolve's
# output, one curve) holds on OUT's curve to TOL, evaluated in 3D by dmeval
# at the record's parameter.
constraint_check() {
	local out="$1" tol="$2" k t x y z
	grep -E '^(point|deriv) ' "$out" | while read -r kw a b c d e f; do
		if [ "$kw" = point ]; then k=0 t=$a x=$b y=$c z=$d
		else k=$a t=$b x=$c y=$d z=$e; fi
		"$BIN/dmeval" -d "$k" -t "$t" "$out" |
		    awk -v k="$k" -v x="$x" -v y="$y" -v z="$z" \
		    '{ c = 3 * k; print $(c + 1) - x; print $(c + 2) - y; print $(c + 3) - z }'
	done | max_within '$1' "$tol"
}
