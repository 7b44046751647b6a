"""The checker's item names, shared words and tasks 1 and 2 (English, Japanese); its own messages are
in texts_cli.py; texts.py merges them."""

ITEMS = {
    # ---- item names ---------------------------------------------------------------------------------------
    "item.star.closed": ("the star is one closed polyline of 6 points", "星形は6点の閉じた折れ線"),
    "item.star.regular": ("the five points form a regular pentagram", "5点が正五芒星をなす"),
    "item.star.place": (
        "radius 80, centred on the origin, top at (0, 80) (the handout's picture)",
        "半径80、原点中心、頂点 (0, 80)（資料の図のとおり）",
    ),
    "item.star.update": (
        "update() runs every frame and moves nothing yet",
        "update() が毎フレーム動き、まだ何も動かさない",
    ),
    "item.turn.moves": ("the star moves", "星形が動く"),
    "item.turn.state": (
        "points moved with the mouse turn from where they are",
        "マウスで動かした点は、その位置から回る",
    ),
    "item.turn.matrix": (
        "one frame is the handout's matrix x' = cos(2π·dt)x + sin(2π·dt)y, y' = −sin(2π·dt)x + cos(2π·dt)y",
        "1フレームが資料の回転行列 x' = cos(2π·dt)x + sin(2π·dt)y, y' = −sin(2π·dt)x + cos(2π·dt)y",
    ),
    "item.turn.dt": ("the angle follows dt (2π·dt a frame)", "回転角が dt に従う（1フレーム 2π·dt）"),
    "item.turn.pins": (
        "a pinned point (fixed = 1, or 2 while the mouse holds it) stays; the others turn",
        "固定した点（fixed = 1、マウスでつかむ間は 2）は動かず、ほかの点は回る",
    ),
    "item.turn.size": ("the star keeps its size", "星形の大きさが変わらない"),
    "item.turn.period": (
        "one turn per second: back at the start after 60 frames",
        "1秒で1回転：60フレーム後に元の位置へ戻る",
    ),
    "item.moves.p1": ("p1 moves", "p1 が動く"),
    "item.moves.chain": ("the chain moves", "鎖が動く"),
    "item.moves.net": ("the net moves", "網が動く"),
    "item.others_stay": (
        "p0 and the other four points stay where they are",
        "p0 と残りの4点は動かない",
    ),
    "item.measure": ("measuring the forces", "力の測定"),
    "item.spring.law": (
        "the spring force fs = −k·(l − l0) along e = (p1 − p0)/l",
        "ばねの力 fs = −k·(l − l0)、向き e = (p1 − p0)/l",
    ),
    "item.spring.segments": (
        "every segment is a spring; the ends feel one",
        "各線分がばね：両端の点は1本のばねを受ける",
    ),
    "item.spring.structural": (
        "structural springs (rows and columns, rest length h)",
        "構造ばね（行と列、自然長 h）",
    ),
    "item.spring.shear": ("shear springs (both diagonals, rest length √2·h)", "せん断ばね（両対角線、自然長 √2·h）"),
    "item.spring.bending": (
        "bending springs (second neighbours, rest length 2·h)",
        "曲げばね（1つ飛ばしの隣、自然長 2·h）",
    ),
    "item.gravity": ("gravity: a = f/m + g", "重力：a = f/m + g"),
    "item.damper": (
        "the damper on the relative velocity: f − c·(v1 − v0)",
        "相対速度にかかるダンパー：f − c·(v1 − v0)",
    ),
    "item.mass": ("a = f/m (the mass)", "a = f/m（質量）"),
    "item.constants": (
        "the constants at the top of the file, and the physics follows them",
        "ファイル冒頭の定数と、物理がそれに従うこと",
    ),
    "item.forces_first": ("all forces before any point moves", "すべての力を計算してから点を動かす"),
    "item.update": ("the update: v = v1 + a·dt, then p = p1 + v·dt", "更新：v = v1 + a·dt、次に p = p1 + v·dt"),
    "item.update.heun": (
        "the modified Euler (Heun) step: p(t+dt) = p(t) + ½(v(t) + v(t+dt))·dt",
        "修正オイラー法（ホイン法）：p(t+dt) = p(t) + ½(v(t) + v(t+dt))·dt",
    ),
    "item.update.net": ("the time step", "時間刻みの更新"),
    "item.fixed": ("fixed points stay where they are, with zero velocity", "固定点は動かず、速度は0のまま"),
    "item.forces": (
        "the forces are sums of the task's springs, dampers and gravity",
        "力がこの課題のばね・ダンパー・重力の和になっている",
    ),
    "item.behaviour": (
        "what update() does matches the answer key in every situation tried",
        "どの状況でも update() の結果が模範解答と一致",
    ),
    "item.meet": ("no NaN when two points meet (l = 0)", "2点が重なっても（l = 0）NaN にならない"),
    "item.reading": ("reading the results", "結果の読み取り"),
    "item.whole_run": ("the whole run", "実行全体"),
    # ---- shared -------------------------------------------------------------------------------------------
    "not_done": (
        "not done yet: nothing moved in one frame; fill in update() (see the TODOs)",
        "まだ手つかず：1フレームで何も動いていません。update() を書いてください（TODO を参照）",
    ),
    "moved_nothing": (
        "one frame moved nothing, from a state with {free} free (fixed = 0): does update() write position, and "
        "test the fixed[...] of the point that it moves?",
        "{free} が自由（fixed = 0）な状態から、1フレームで何も動きませんでした：update() は position に書いていますか。"
        "動かす点自身の fixed[...] を調べていますか",
    ),
    "probe.raised": ("update() raised an error: {error}", "update() でエラーが起きました：{error}"),
    "probe.unusable": (
        "update() gave no usable positions (wrong field shapes or types?)",
        "update() の結果が使えません（フィールドの形や型の誤り？）",
    ),
    "moves.ok": ("the update moves the knots", "更新で点が動く"),
    "stay.ok": ("only p1 moves", "p1 だけが動く"),
    "stay.moved": (
        "points other than p1 moved by up to {d}; in task 3 only p1 = position[1] moves",
        "p1 以外の点が最大 {d} 動きました。課題3で動くのは p1 = position[1] だけです",
    ),
    "measure.failed": (
        "the forces could not be measured: update() gave no usable numbers on the checker's states {error}",
        "力を測定できませんでした：チェッカーの状態で update() が使える数値を返しませんでした {error}",
    ),
    "measure.nan": (
        "update() gives NaN or Inf (or moves no free point) on the checker's states, so its forces cannot be measured",
        "チェッカーの状態で update() の結果が NaN や Inf になる（または自由な点が動かない）ため、力を測定できません",
    ),
    # ---- tasks 1 and 2 ------------------------------------------------------------------------------------
    "star.points_bad": ("position must be a list of (x, y) points", "position は (x, y) の点のリストにしてください"),
    "star.not_done": (
        "not done yet: position still holds the handout's two starting points; put the star's 6 points there",
        "まだ手つかず：position が資料の最初の2点のままです。星形の6点を入れてください",
    ),
    "star.count": (
        "expected 6 points with the last equal to the first; found {n} points, first {first}, last {last}",
        "最後が最初と同じ6点のはずが、{n}点でした（最初 {first}、最後 {last}）",
    ),
    "star.closed_ok": ("6 points, the last closes the polyline", "6点、最後の点で折れ線が閉じる"),
    "star.radii": (
        "the points are not on one circle around their centre: radii {radii}",
        "点が中心の周りの1つの円の上にありません：半径 {radii}",
    ),
    "star.regular_ok": (
        "each line joins every second vertex of a regular pentagon",
        "正五角形の頂点を1つおきに結んでいる",
    ),
    "star.pentagon": (
        "that is a pentagon: a star joins every second vertex (steps of 144°)",
        "それは五角形です：星形は頂点を1つおきに結びます（144°ずつ）",
    ),
    "star.turns": (
        "the turns between points should all be 144°; found {steps}°",
        "点と点の間の角度はすべて144°のはずが、{steps}°でした",
    ),
    "star.place_ok": ("as in the handout's screenshot", "資料のスクリーンショットのとおり"),
    "star.place": (
        "the handout's star has radius 80 centred on the origin with its top at (0, 80); yours has radius {r} "
        "centred at {c}, top {top}",
        "資料の星形は半径80、原点中心、頂点 (0, 80) です。このファイルでは半径 {r}、中心 {c}、頂点 {top}",
    ),
    "still.ok": ("two frames of update(): every point stays", "update() を2フレーム：どの点も動かない"),
    "still.no_update": (
        "the file has no update(position, velocity, fixed): the app calls it every frame, even in task 1",
        "update(position, velocity, fixed) がありません：課題1でも、アプリは毎フレームこれを呼びます",
    ),
    "still.raised": (
        "update() raised {error}: the app calls it every frame, even in task 1, and would stop",
        "update() でエラー {error}：課題1でもアプリは毎フレーム呼ぶので、そこで止まります",
    ),
    "still.moved": (
        "update() moved the points by {d}: task 1 only draws, nothing moves yet",
        "update() が点を {d} 動かしました：課題1は描くだけで、まだ何も動きません",
    ),
    "turn.moves_ok": ("it turns", "回っている"),
    "turn.state_ok": ("each frame turns the points as they are now", "毎フレーム、今の位置の点を回している"),
    "turn.snaps_back": (
        "frame {f}: {a} should be at {want}, found {got}, a point of the handout's star: the file turns a copy of "
        "the star it started with, so a point the mouse moved snaps back. Turn position[i] as it is now",
        "フレーム{f}：{a} は {want} のはずが {got}（資料の星形の点）でした。最初の星形のコピーを回しているので、"
        "マウスで動かした点が元に戻ります。今の position[i] を回してください",
    ),
    "turn.state_off": (
        "frame {f}, from points that the mouse moved: {a} should be at {want} (the file's own turn of one frame, "
        "applied to where the points are), found {got}",
        "フレーム{f}、マウスで動かした点から：{a} は {want}（このファイル自身の1フレームの回転を今の位置に掛けたもの）"
        "のはずが {got} でした",
    ),
    "turn.ok": ("the precomputed matrix, applied to the previous state", "あらかじめ求めた行列を前の状態に掛けている"),
    "turn.in_place": (
        "in place: y' was computed from the already-updated x' (so the star shrinks); keep the old x",
        "その場で更新しています：更新済みの x' から y' を計算しています（星形が縮みます）。元の x を残してください",
    ),
    "turn.ccw": (
        "it turns counter-clockwise: the handout's matrix turns clockwise (+sin·y in x', −sin·x in y')",
        "反時計回りです：資料の行列は時計回りです（x' に +sin·y、y' に −sin·x）",
    ),
    "turn.degrees": (
        "the angle is in degrees: ti.cos and ti.sin take radians, 2π·dt per frame",
        "角度が度になっています：ti.cos と ti.sin はラジアンを取ります。1フレーム 2π·dt です",
    ),
    "turn.to_degrees": (
        "the angle was converted to degrees: 2π·dt is already in radians",
        "角度を度に変換しています：2π·dt はもともとラジアンです",
    ),
    "turn.in_place_ccw": (
        "in place and counter-clockwise: keep the old x for y', and turn clockwise",
        "その場で更新していて、しかも反時計回りです：y' には元の x を使い、時計回りにしてください",
    ),
    "turn.angle": (
        "one frame turns the star by {deg}°; one turn per second at dt = 1/60 is {want}° a frame",
        "1フレームで {deg}° 回っています。dt = 1/60 で1秒1回転なら1フレーム {want}° です",
    ),
    "turn.other": (
        "after one frame {a} should be at {want}; found {got}",
        "1フレーム後、{a} は {want} のはずが {got} でした",
    ),
    "turn.mirrored": (
        "one frame mirrors the star instead of turning it (its matrix has determinant −1): after one frame {a} "
        "should be at {want}, found {got}; a turn has +sin·y in x' and −sin·x in y'",
        "1フレームで星形が回らずに鏡映しになっています（行列式が −1）：1フレーム後、{a} は {want} のはずが {got} "
        "でした。回転は x' に +sin·y、y' に −sin·x です",
    ),
    "turn.pins_ok": ("pinned points stay, the others turn", "固定した点は動かず、ほかの点は回る"),
    "turn.pin_moved": (
        "frame {f}: {a} is pinned (fixed = {pin}) and should stay at {want}, found {got}: turn a point only when "
        "fixed[i] == 0",
        "フレーム{f}：{a} は固定されていて（fixed = {pin}）{want} にとどまるはずが {got} でした。fixed[i] == 0 の"
        "点だけを回してください",
    ),
    "turn.pin_free": (
        "frame {f}: with some points pinned, the free {a} should turn to {want}, found {got}",
        "フレーム{f}：固定した点があるとき、自由な {a} は {want} へ回るはずが {got} でした",
    ),
    "turn.dt_value": (
        "your file's dt = {dt}; the handout's dt = {want}",
        "ファイルでは dt = {dt} です。資料では dt = {want}",
    ),
    "turn.dt_ok": ("the angle is 2π·dt: it follows dt", "回転角は 2π·dt：dt に従う"),
    "size.ok": ("every point keeps its distance from the origin", "どの点も原点からの距離が変わらない"),
    "size.shrinks": (
        "the top point's distance from the origin went from {r0} to {r60} in 60 frames (computing y' from the "
        "already-updated x shrinks the star)",
        "頂点の原点からの距離が60フレームで {r0} から {r60} に変わりました（更新済みの x から y' を計算すると星形が"
        "縮みます）",
    ),
    "period.ok": ("every point is back after 60 frames (1 s)", "60フレーム（1秒）後にすべての点が元の位置"),
    "period.off": (
        "after 60 frames (1 s) the star should be back at its start; point 0 is off by {off} (turned {deg}°)",
        "60フレーム（1秒）後に星形は元の位置に戻るはずですが、点0が {off} ずれています（{deg}° 回転）",
    ),
}

# each item's name in a word or two (English, ASCII): the live window's checker list, where space is short
SHORT = {
    "item.star.closed": "closed",
    "item.star.regular": "pentagram",
    "item.star.place": "place",
    "item.star.update": "moves nothing",
    "item.turn.moves": "moves",
    "item.turn.state": "from the state",
    "item.turn.matrix": "matrix",
    "item.turn.dt": "dt",
    "item.turn.pins": "pins",
    "item.turn.size": "size",
    "item.turn.period": "period",
    "item.moves.p1": "p1 moves",
    "item.moves.chain": "moves",
    "item.moves.net": "moves",
    "item.others_stay": "others stay",
    "item.measure": "measuring",
    "item.spring.law": "spring law",
    "item.spring.segments": "segments",
    "item.spring.structural": "structural",
    "item.spring.shear": "shear",
    "item.spring.bending": "bending",
    "item.gravity": "gravity",
    "item.damper": "damper",
    "item.mass": "mass",
    "item.constants": "constants",
    "item.forces_first": "forces first",
    "item.update": "update",
    "item.update.heun": "Heun step",
    "item.update.net": "time step",
    "item.fixed": "fixed points",
    "item.forces": "forces",
    "item.behaviour": "answer key",
    "item.meet": "l = 0",
    "item.reading": "reading",
    "item.whole_run": "whole run",
    "error": "the file runs",
}
