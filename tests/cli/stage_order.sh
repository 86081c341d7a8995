# The folders of src/ form one order, written once in src/README: a file
# includes headers of its own folder and of earlier folders only.  This
# fails on any backward include, and on a folder the order leaves out.
order=$(sed -n 's/^order: *//p' src/README)
[ -n "$order" ] || { echo "src/README has no 'order:' line"; exit 1; }
declare -A rank
i=0
for s in $order; do rank[$s]=$i; i=$((i + 1)); done
bad=0
for dir in src/*/; do
	stage=$(basename "$dir")
	if [ -z "${rank[$stage]:-}" ]; then
		echo "src/$stage is not in the order of src/README"
		bad=1
		continue
	fi
	own=${rank[$stage]}
	while IFS=: read -r file line text; do
		target=${text#*\#include \"}
		target=${target%%/*}
		[ -n "$target" ] && [ -n "${rank[$target]:-}" ] || continue
		if [ "${rank[$target]}" -gt "$own" ]; then
			echo "$file:$line: $stage includes the later stage $target: $text"
			bad=1
		fi
	done < <(grep -n '#include "[a-z_]*/' "$dir"*.[ch])
done
# Each library's header is included by one file of ours, its codec.
for h in png.h openexr.h; do
	n=$(grep -l "#include <$h>" src/*/*.[ch] | wc -l)
	[ "$n" -eq 1 ] || { echo "<$h> is included by $n files, not 1"; bad=1; }
done
exit $bad
