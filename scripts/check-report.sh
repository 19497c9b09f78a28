#!/usr/bin/env bash
# Checks that a report page fits the browser window: loads REPORT.html in headless Chromium at
# 1000, 1280 and 1600 px wide and fails when the page scrolls sideways or any element reaches
# past the right edge of the window (elements inside a horizontally scrolling box, such as the
# wide tables, count as the box). Usage: scripts/check-report.sh REPORT.html [WIDTH...]
# Needs the Debian package chromium (installed by scripts/install-deps.sh).
set -euo pipefail
page=${1:?usage: scripts/check-report.sh REPORT.html [WIDTH...]}
shift
widths=("$@")
[ ${#widths[@]} -gt 0 ] || widths=(1000 1280 1600)
chrome=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chrome" ] || { echo "check-report: chromium not found (install the Debian package chromium)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The page has no scripts of its own; a copy gets one that measures and writes the result into
# the DOM, which --dump-dom prints.
cat > "$tmp/measure.js" <<'JS'
<script>
window.addEventListener('load', function () {
  var vw = document.documentElement.clientWidth, worst = 0, what = '';
  function scrolls(el) {
    for (var p = el.parentElement; p; p = p.parentElement) {
      var o = getComputedStyle(p).overflowX;
      if (o === 'auto' || o === 'scroll' || o === 'hidden') return true;
    }
    return false;
  }
  var all = document.body.getElementsByTagName('*');
  for (var i = 0; i < all.length; i++) {
    var el = all[i];
    if (el.id === 'ehs-measure' || scrolls(el)) continue;
    var r = el.getBoundingClientRect().right;
    if (r > worst) { worst = r; what = el.tagName.toLowerCase() + (el.className ? '.' + el.className : ''); }
  }
  var d = document.createElement('pre');
  d.id = 'ehs-measure';
  d.textContent = 'EHS-MEASURE viewport=' + vw + ' scrollWidth=' + document.documentElement.scrollWidth +
                  ' right=' + Math.ceil(worst) + ' widest=' + what + ' END';
  document.body.appendChild(d);
});
</script>
JS
sed -e "/<\/body>/{r $tmp/measure.js" -e 'd}' "$page" > "$tmp/page.html"
echo '</body></html>' >> "$tmp/page.html"
fail=0
for w in "${widths[@]}"; do
  line=$(timeout 120 "$chrome" --headless --disable-gpu --no-sandbox --hide-scrollbars --window-size="$w,900" \
         --virtual-time-budget=5000 --dump-dom "file://$tmp/page.html" 2>/dev/null | grep -o 'EHS-MEASURE[^<]*END' || true)
  [ -n "$line" ] || { echo "check-report: $page at $w px: chromium printed no measurement" >&2; fail=1; continue; }
  vw=$(sed 's/.*viewport=\([0-9]*\).*/\1/' <<<"$line")
  sw=$(sed 's/.*scrollWidth=\([0-9]*\).*/\1/' <<<"$line")
  right=$(sed 's/.*right=\([0-9]*\).*/\1/' <<<"$line")
  widest=$(sed 's/.*widest=\([^ ]*\) END/\1/' <<<"$line")
  if [ "$sw" -gt "$vw" ] || [ "$right" -gt "$vw" ]; then
    echo "check-report: $page at $w px: wider than the window (viewport $vw px, page $sw px, $widest reaches $right px)" >&2
    fail=1
  else
    echo "check-report: $page at $w px: fits (viewport $vw px, page $sw px, rightmost edge $right px)"
  fi
done
exit $fail
