# scenes/gallery makes a page that a real browser shows whole: the gallery
# of three quick scenes at 64x48 (with POV-Ray's pictures of their exports
# when povray is installed) is opened in Debian's headless chromium, which
# must find every picture of index.html loaded (complete, with a natural
# width), the captions naming each scene, and a contact sheet beside the
# page.  The check runs in a page of its own in $TEST_TMP that holds
# index.html in a frame (the gallery's page has no scripts).  Skips (77)
# without chromium, ImageMagick's montage or a built cscene.
. "$(dirname "$0")/lib.sh"
here=$(cd "$(dirname "$0")/../.." && pwd) || exit 1
[ -x "$CSCENE" ] || { echo "no $CSCENE"; exit 77; }
command -v montage >/dev/null || { echo "no ImageMagick montage"; exit 77; }
command -v chromium >/dev/null || { echo "no chromium (Debian package chromium)"; exit 77; }

out=$TEST_TMP/gallery
scenes=(newton_prism napkin_ring crystal_ball)
files=()
for name in "${scenes[@]}"; do files+=("$here/scenes/$name.csc"); done
CSCENE=$CSCENE "$here/scenes/gallery" -W 64 -H 48 -j 1 "$out" "${files[@]}" \
	>"$TEST_TMP/stdout" 2>"$TEST_TMP/stderr" ||
	die "scenes/gallery failed"
want=${#scenes[@]}
command -v povray >/dev/null && want=$((want * 2))
[ -s "$out/contact.png" ] || die "no contact sheet"

cat >"$out/check.html" <<'EOF'
<!DOCTYPE html>
<html><body>
<iframe id="page" src="index.html"></iframe>
<script>
window.onload = function () {
  var doc = document.getElementById("page").contentDocument;
  var loaded = 0, broken = [];
  for (var i = 0; i < doc.images.length; i++) {
    var im = doc.images[i];
    if (im.complete && im.naturalWidth > 0) loaded++;
    else broken.push(im.getAttribute("src"));
  }
  var names = [];
  var captions = doc.getElementsByTagName("figcaption");
  for (var i = 0; i < captions.length; i++)
    names.push(captions[i].getElementsByTagName("b")[0].textContent);
  var p = document.createElement("p");
  p.id = "result";
  p.textContent = "images " + doc.images.length + " loaded " + loaded +
    " broken [" + broken.join(" ") + "] names [" + names.join(" ") + "]";
  document.body.appendChild(p);
};
</script>
</body></html>
EOF
# --allow-file-access-from-files lets the check page read the framed page;
# the virtual time budget lets the page and its pictures load first
timeout 120 chromium --headless --no-sandbox --disable-gpu \
	--user-data-dir="$TEST_TMP/chromium" --allow-file-access-from-files \
	--virtual-time-budget=10000 --dump-dom "file://$out/check.html" \
	>"$TEST_TMP/dom" 2>"$TEST_TMP/chromium.log" || {
	tail -n 20 "$TEST_TMP/chromium.log"
	die "chromium failed"
}
result=$(grep -o '<p id="result">[^<]*' "$TEST_TMP/dom" | sed 's/.*>//')
echo "chromium: $result"
[ -n "$result" ] || die "the check page did not run (no result in the DOM)"
case $result in
"images $want loaded $want broken [] names [${scenes[*]}]") ;;
*) die "expected $want pictures, all loaded, for ${scenes[*]}" ;;
esac
exit 0
