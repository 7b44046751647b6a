"""The shrunk counterexample's words (English, Japanese); texts.py merges them, explain.py fills them in."""

SHRINK = {
    "behaviour.shrunk": (
        "the smallest situation found ({variant}; {frames}): {where}: {a}'s {quantity} should be {want}, found "
        "{got}; {why}",
        "違いが出る最も小さな状況（{variant}、{frames}）：{where}：{a} の{quantity}は {want} のはずが {got} でした。"
        "{why}",
    ),
    "shrunk.unsupported": (
        "differs from the handout's, but no single cause of this term holds in every situation tried, so none is "
        "named: see the smallest situation where the file differs (what update() does)",
        "資料とは違いますが、試したすべての状況で成り立つ原因が一つに決まらないため、原因は挙げません。違いが出る最も"
        "小さな状況（update() の動き）を見てください",
    ),
    "forces.unexplained.shrunk": (
        "{a}'s forces are not a sum of the task's spring, damper and gravity terms ({res} of them left unexplained "
        "by the best such sum): the smallest situation where they differ is under what update() does",
        "{a} の力が、この課題のばね・ダンパー・重力の項の和になっていません（最もよく合う和でも {res} が残ります）。"
        "違いが出る最も小さな状況は「update() の動き」にあります",
    ),
    "shrunk.where.rest": (
        "every knot at rest, each spring at its rest length",
        "すべての質点が静止し、ばねはすべて自然長",
    ),
    "shrunk.where.moved": (
        "from rest, only {j} moved {d} along {axis}{spring}",
        "静止状態から {j} だけを {axis} 方向に {d} 動かす{spring}",
    ),
    "shrunk.where.moving": (
        "from rest, only {j} moving at {u} along {axis}",
        "静止状態から {j} だけが {axis} 方向に速さ {u} で動く",
    ),
    "shrunk.where.drift": (
        "from rest, every knot moving together at {u} along {axis}",
        "静止状態からすべての質点が {axis} 方向に速さ {u} でそろって動く",
    ),
    "shrunk.where.pinned": (
        "from rest, only {j} moved {d} along {axis} and fixed (fixed = {pin})",
        "静止状態から {j} だけを {axis} 方向に {d} 動かして固定（fixed = {pin}）",
    ),
    "shrunk.where.frames": (
        "from rest, only {j} moved {d} along {axis}{spring}",
        "静止状態から {j} だけを {axis} 方向に {d} 動かす{spring}",
    ),
    "shrunk.spring.stretched": (
        " (the spring {a}–{b} stretched from {rest} to {length})",
        "（ばね {a}–{b} が {rest} から {length} に伸びる）",
    ),
    "shrunk.spring.compressed": (
        " (the spring {a}–{b} compressed from {rest} to {length})",
        "（ばね {a}–{b} が {rest} から {length} に縮む）",
    ),
    "shrunk.variant.small-dt": ("the handout's constants, dt = {dt}", "資料の定数、dt = {dt}"),
    "shrunk.variant.written": ("the handout's constants, dt = {dt}", "資料の定数、dt = {dt}"),
    "shrunk.variant.alone": ("{name} alone changed to {value}", "{name} だけを {value} に変更"),
    "shrunk.variant.longer": ("a chain of {n} points", "{n} 点の鎖"),
    "shrunk.variant.resized": ("a {ni}×{nj} net, NI = {ni}, NJ = {nj}", "{ni}×{nj} の網、NI = {ni}、NJ = {nj}"),
    "shrunk.variant.changed": ("the constants changed: {values}", "定数を変更：{values}"),
    "shrunk.frames.one": ("one frame", "1フレーム"),
    "shrunk.frames.many": ("frame {f} of {n}", "{n}フレーム中の{f}フレーム目"),
    "shrunk.quantity.acceleration": ("acceleration Δv/dt", "加速度 Δv/dt"),
    "shrunk.quantity.position": ("position after the frame", "フレーム後の位置"),
    "shrunk.when.moved": ("when {j} moves along {axis}", "{j} が {axis} 方向に動いたとき"),
    "shrunk.when.moving": ("when {j} moves at a speed along {axis}", "{j} が {axis} 方向に速度を持つとき"),
    "shrunk.why.memory": (
        "the same state gave another result when it came again: update() keeps something from one call to the next "
        "(a field or a variable that is not reset, or a state measured once)",
        "同じ状態をもう一度与えると結果が変わりました：update() が前の呼び出しの何かを残しています（リセットしない"
        "フィールドや変数、一度だけ測った状態）",
    ),
    "shrunk.why.first_call": (
        "the file treats the state it was first called with as the rest state: its springs' rest lengths come from "
        "that first call (the window loads a saved file in the middle of a run, from wherever the knots are); use "
        "l0 (or h and its multiples)",
        "最初に呼ばれたときの状態を自然長の状態として扱っています：ばねの自然長を最初の呼び出しで測っています（ウィンドウは"
        "保存したファイルを実行の途中、質点がどこにあってもそこから読み込みます）。l0（または h とその倍数）を使って"
        "ください",
    ),
    "shrunk.where.first": (
        "the state update() was first called with, at rest",
        "update() が最初に呼ばれたときの状態（静止）",
    ),
    "shrunk.why.slightly": (
        "{a}'s {quantity} changes about as it should {when}, but not exactly: a term is off by a little",
        "{when}、{a} の{quantity}はほぼ正しく変わりますが、正確ではありません：どこかの項が少しずれています",
    ),
    "shrunk.where.again": (
        "every knot at rest again, after the other situations",
        "ほかの状況のあとで、もう一度すべての質点が静止した状態",
    ),
    "shrunk.why.rest": (
        "it differs already at rest, where every spring is at its rest length",
        "ばねがすべて自然長の静止状態ですでに違います",
    ),
    "shrunk.why.pinned": (
        "a knot with fixed = {pin} stays where it is, its velocity 0",
        "fixed = {pin} の質点はその場にとどまり、速度は0のままです",
    ),
    "shrunk.why.frames": (
        "the frames before frame {f} match: what one frame leaves behind differs",
        "{f}フレーム目より前は一致します：1フレームが次に残すものが違います",
    ),
    "shrunk.why.none": (
        "{a}'s {quantity} does not change {when}, and it should",
        "{when}、{a} の{quantity}が変わりません（変わるはずです）",
    ),
    "shrunk.why.twice": (
        "{a}'s {quantity} changes twice as much as it should {when}",
        "{when}、{a} の{quantity}の変化が本来の2倍です",
    ),
    "shrunk.why.half": (
        "{a}'s {quantity} changes half as much as it should {when}",
        "{when}、{a} の{quantity}の変化が本来の半分です",
    ),
    "shrunk.why.opposite": (
        "{a}'s {quantity} changes the opposite way {when}",
        "{when}、{a} の{quantity}が逆向きに変わります",
    ),
    "shrunk.why.other": (
        "{a}'s {quantity} changes {ratio} times as much as it should {when}",
        "{when}、{a} の{quantity}の変化が本来の {ratio} 倍です",
    ),
    "shrunk.why.direction": (
        "{a}'s {quantity} changes in another direction than it should {when}",
        "{when}、{a} の{quantity}が本来とは別の向きに変わります",
    ),
    "shrunk.why.should_not": (
        "{a}'s {quantity} changes {when}, and it should not",
        "{when}、{a} の{quantity}が変わります（変わらないはずです）",
    ),
    "shrunk.why.drift": (
        "{a}'s {quantity} changes when every knot moves together, though no spring's length or relative velocity "
        "changes",
        "すべての質点がそろって動くと {a} の{quantity}が変わります。ばねの長さも相対速度も変わらないのにです",
    ),
    "shrunk.but.stretched": (
        "; it matches while the spring is stretched (l > l0)",
        "。ばねが伸びているとき（l > l0）は一致します",
    ),
    "shrunk.but.compressed": (
        "; it matches while the spring is compressed (l < l0)",
        "。ばねが縮んでいるとき（l < l0）は一致します",
    ),
    "shrunk.but.sign": ("; it matches when {j} moves the other way", "。{j} を逆向きに動かすと一致します"),
    "shrunk.but.axis": ("; it matches when {j} moves along {axis}", "。{j} を {axis} 方向に動かすと一致します"),
}
