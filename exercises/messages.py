"""Every name and message the checker shows, in English and Japanese (the handout's language and terms).

`say(key, lang, **params)` renders one. Keys ending in a ratio word (".half", ".twice", ".other") are chosen by the
judgement. tests/test_messages.py checks that both languages have every key and the same placeholders.
"""

import os

from sim.methods import REGISTRY

LANGS = ("en", "ja")

M = {
    # ---- item names ---------------------------------------------------------------------------------------
    "item.star.closed": ("the star is one closed polyline of 6 points", "星形は6点の閉じた折れ線"),
    "item.star.regular": ("the five points form a regular pentagram", "5点が正五芒星をなす"),
    "item.star.place": (
        "radius 80, centred on the origin, top at (0, 80) (the handout's picture)",
        "半径80、原点中心、頂点 (0, 80)（資料の図のとおり）",
    ),
    "item.turn.moves": ("the star moves", "星形が動く"),
    "item.turn.matrix": (
        "one frame is the handout's matrix x' = cos(2π·dt)x + sin(2π·dt)y, y' = −sin(2π·dt)x + cos(2π·dt)y",
        "1フレームが資料の回転行列 x' = cos(2π·dt)x + sin(2π·dt)y, y' = −sin(2π·dt)x + cos(2π·dt)y",
    ),
    "item.turn.dt": ("the angle follows dt (2π·dt a frame)", "回転角が dt に従う（1フレーム 2π·dt）"),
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
    "item.trajectory.handout": (
        "{frames} frames from the handout's start match the answer key",
        "資料の初期状態から{frames}フレームが模範解答と一致",
    ),
    "item.trajectory.star": (
        "{frames} frames from the star match the answer key",
        "星形から{frames}フレームが模範解答と一致",
    ),
    "item.trajectory.net": (
        "{frames} frames from the net match the answer key",
        "網の初期状態から{frames}フレームが模範解答と一致",
    ),
    "item.meet": ("no NaN when two points meet (l = 0)", "2点が重なっても（l = 0）NaN にならない"),
    "item.reading": ("reading the results", "結果の読み取り"),
    "item.whole_run": ("the whole run", "実行全体"),
    # ---- shared -------------------------------------------------------------------------------------------
    "not_done": (
        "not done yet: nothing moved in one frame; fill in update() (see the TODOs)",
        "まだ手つかず：1フレームで何も動いていません。update() を書いてください（TODO を参照）",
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
        "チェッカーの状態で update() が NaN や Inf を返す（または自由な点が動かない）ため、力を測定できません",
    ),
    # ---- springs ------------------------------------------------------------------------------------------
    "spring.ok.segment": ("k = {k}, rest length l0 = {rest}, along e", "k = {k}、自然長 l0 = {rest}、向き e"),
    "spring.ok.structural": ("k = {k}, rest length h = {rest}, every direction", "k = {k}、自然長 h = {rest}、全方向"),
    "spring.ok.shear": ("k = {k}, rest length √2·h = {rest}, every direction", "k = {k}、自然長 √2·h = {rest}、全方向"),
    "spring.ok.bending": ("k = {k}, rest length 2·h = {rest}, every direction", "k = {k}、自然長 2·h = {rest}、全方向"),
    "spring.extra": (
        "{a} feels a spring to {b}, which task {task} does not have",
        "{a} が {b} とのばねの力を受けています。課題{task}にそのばねはありません",
    ),
    "spring.missing.segment": (
        "the springs are missing: the points feel no spring force",
        "ばねがありません：点にばねの力がかかっていません",
    ),
    "spring.missing.structural": (
        "the structural springs are missing: springs to the next knot along rows and columns, rest length h",
        "構造ばねがありません：行と列の隣の質点とのばね、自然長 h",
    ),
    "spring.missing.shear": (
        "the shear springs are missing: springs along both diagonals, rest length √2·h",
        "せん断ばねがありません：両対角線方向のばね、自然長 √2·h",
    ),
    "spring.missing.bending": (
        "the bending springs are missing: springs to the second neighbour along rows and columns, rest length 2·h",
        "曲げばねがありません：行と列で1つ飛ばしの質点とのばね、自然長 2·h",
    ),
    "spring.one_way": (
        "the springs act one way only: {b} feels no spring towards {dirs} (to {a}), though {a} feels the same "
        "spring; every spring pulls both of its ends (Newton's third law)",
        "ばねが片方向にしか働いていません：{b} は {dirs} 方向（{a} とのばね）の力を受けていませんが、{a} は同じばねの"
        "力を受けています。ばねは両端を引きます（作用・反作用の法則）",
    ),
    "spring.ends": (
        "the end points feel no spring: position[0] feels the spring to position[1], and position[points − 1] "
        "the one to position[points − 2]",
        "両端の点にばねの力がかかっていません：position[0] は position[1] とのばね、position[points − 1] は "
        "position[points − 2] とのばねの力を受けます",
    ),
    "spring.missing_one": ("{a} feels no spring to {b}", "{a} に {b} とのばねの力がかかっていません"),
    "spring.unnormalised": (
        "the spring force grows as (l − l0)·d: e = d/l is missing (the direction must be a unit vector: divide by l)",
        "ばねの力が (l − l0)·d に比例しています：e = d/l の正規化がありません（向きは単位ベクトル：l で割る）",
    ),
    "spring.sign": (
        "the spring force has the wrong sign: fs = −k·x pulls the points together when the spring is stretched "
        "(x = l − l0 > 0)",
        "ばねの力の符号が逆です：fs = −k·x は、ばねが伸びている（x = l − l0 > 0）とき点を引き寄せます",
    ),
    "spring.sign_or_update": (
        "the spring force has the wrong sign: fs = −k·x pulls the points together when the spring is stretched "
        "(x = l − l0 > 0); or, if the force is right, the update has v −= a·dt (with the spring as the only "
        "force, the two look the same)",
        "ばねの力の符号が逆です：fs = −k·x は、ばねが伸びている（x = l − l0 > 0）とき点を引き寄せます。力が正しい"
        "なら、更新が v −= a·dt になっています（力がばねだけのときは、この2つは同じに見えます）",
    ),
    "spring.k.half": (
        "k behaves as {k}, half the handout's {want}",
        "k が {k} として働いています。資料の {want} の半分です",
    ),
    "spring.k.twice": (
        "k behaves as {k}, twice the handout's {want}",
        "k が {k} として働いています。資料の {want} の2倍です",
    ),
    "spring.k.other": (
        "k behaves as {k}; the handout's k = {want}",
        "k が {k} として働いています。資料では k = {want}",
    ),
    "spring.k.negative": (
        "the spring force has the wrong sign: fs = −k·x",
        "ばねの力の符号が逆です：fs = −k·x",
    ),
    "spring.k_at": (
        "the spring between {a} and {b} behaves as k = {k}; the handout's k = {want}",
        "{a} と {b} の間のばねが k = {k} として働いています。資料では k = {want}",
    ),
    "spring.rest.segment": (
        "the spring's rest length is {rest}{as_}; it should be l0 = {want}",
        "ばねの自然長が {rest}{as_} です。l0 = {want} のはずです",
    ),
    "spring.rest.structural": (
        "the structural springs' rest length is {rest}{as_}; it should be h = {want}",
        "構造ばねの自然長が {rest}{as_} です。h = {want} のはずです",
    ),
    "spring.rest.shear": (
        "the shear springs' rest length is {rest}{as_}; it should be √2·h = {want} (a diagonal is √2·h long)",
        "せん断ばねの自然長が {rest}{as_} です。√2·h = {want} のはずです（対角線の長さは √2·h）",
    ),
    "spring.rest.bending": (
        "the bending springs' rest length is {rest}{as_}; it should be 2·h = {want}",
        "曲げばねの自然長が {rest}{as_} です。2·h = {want} のはずです",
    ),
    # ---- gravity ------------------------------------------------------------------------------------------
    "gravity.ok": ("g = {g}", "g = {g}"),
    "gravity.not_yet": (
        "task {task} has no gravity yet (measured {g}); task 5 adds a = f/m + g",
        "課題{task}にはまだ重力はありません（測定値 {g}）。重力は課題5で a = f/m + g として加えます",
    ),
    "gravity.at": (
        "{a} feels gravity {g}; every point feels g = {want}",
        "{a} の重力が {g} です。すべての点に g = {want} がかかります",
    ),
    "gravity.missing": ("gravity is missing: a = f/m + g with g = {want}", "重力がありません：a = f/m + g、g = {want}"),
    "gravity.up": ("gravity points up: measured {g}, expected {want}", "重力が上向きです：測定値 {g}、正しくは {want}"),
    "gravity.axis": (
        "gravity measured {g}, expected {want}: y is up",
        "重力の測定値 {g}、正しくは {want}：y 軸が上です",
    ),
    "gravity.size.half": (
        "gravity measured {g}, half the handout's {want}",
        "重力の測定値 {g}：資料の {want} の半分です",
    ),
    "gravity.size.twice": (
        "gravity measured {g}, twice the handout's {want}",
        "重力の測定値 {g}：資料の {want} の2倍です",
    ),
    "gravity.size.negative": (
        "gravity points up: measured {g}, expected {want}",
        "重力が上向きです：測定値 {g}、正しくは {want}",
    ),
    "gravity.size.other": ("gravity measured {g}, expected {want}", "重力の測定値 {g}、正しくは {want}"),
    "gravity.other": ("gravity measured {g}, expected {want}", "重力の測定値 {g}、正しくは {want}"),
    # ---- the damper ---------------------------------------------------------------------------------------
    "damper.not_yet": (
        "task {task} has no damper yet; task 6 adds it",
        "課題{task}にはまだダンパーはありません。ダンパーは課題6で加えます",
    ),
    "damper.missing": (
        "the damper is missing: the force on p1 is f − c·(v1 − v0) with c = {c}",
        "ダンパーがありません：p1 にかかる力は f − c·(v1 − v0)、c = {c}",
    ),
    "damper.absolute": (
        "the damper acts on the absolute velocity (−c·v1); the handout's damper acts on the relative velocity: "
        "f − c·(v1 − v0)",
        "ダンパーが絶対速度（−c·v1）にかかっています。資料のダンパーは相対速度にかかります：f − c·(v1 − v0)",
    ),
    "damper.axial": (
        "the damper acts only along the spring; the handout's damper −c·(v1 − v0) acts on the whole relative velocity",
        "ダンパーがばねの方向にしか働いていません。資料のダンパー −c·(v1 − v0) は相対速度全体にかかります",
    ),
    "damper.axial_ok": (
        "an axial dashpot (projected on each spring), c = {c}: accepted",
        "ばね方向に射影したダンパー、c = {c}：可",
    ),
    "damper.ok": ("c = {c}, on the relative velocity", "c = {c}、相対速度にかかる"),
    "damper.sign": (
        "the damper adds energy: the force on p1 must be f − c·(v1 − v0)",
        "ダンパーがエネルギーを増やしています：p1 にかかる力は f − c·(v1 − v0) です",
    ),
    "damper.c.half": (
        "c behaves as {cm}, half the handout's {c}",
        "c が {cm} として働いています。資料の {c} の半分です",
    ),
    "damper.c.twice": (
        "c behaves as {cm}, twice the handout's {c}",
        "c が {cm} として働いています。資料の {c} の2倍です",
    ),
    "damper.c.negative": (
        "the damper adds energy: the force on p1 must be f − c·(v1 − v0)",
        "ダンパーがエネルギーを増やしています：p1 にかかる力は f − c·(v1 − v0) です",
    ),
    "damper.c.other": ("c behaves as {cm}; the handout's c = {c}", "c が {cm} として働いています。資料では c = {c}"),
    "damper.one_way": (
        "{a} feels no damper towards {b}, though the spring is there: each spring's damper acts on both ends",
        "{a} に {b} とのダンパーの力がかかっていません。ダンパーはばねの両端に働きます",
    ),
    "damper.other": (
        "the damper does not match f − c·(v1 − v0) with c = {c}",
        "ダンパーが f − c·(v1 − v0)（c = {c}）と一致しません",
    ),
    # ---- mass and constants -------------------------------------------------------------------------------
    "mass.ok": ("the forces are divided by m, gravity is not", "力は m で割られ、重力は割られていない"),
    "mass.times": (
        "the forces are multiplied by m: a = f/m, not f·m (seen with m = {m})",
        "力に m を掛けています：a = f·m ではなく a = f/m です（m = {m} で確認）",
    ),
    "mass.unused": (
        "the forces are not divided by m: a = f/m (with m = {m} the springs did not weaken; is 1 written where m "
        "belongs?)",
        "力が m で割られていません：a = f/m（m = {m} にしてもばねが弱まりませんでした。m のところに 1 と書いて"
        "いませんか？）",
    ),
    "mass.gravity_divided": (
        "gravity is divided by m: g is already an acceleration, a = f/m + g (seen with m = {m})",
        "重力を m で割っています：g はもともと加速度です。a = f/m + g（m = {m} で確認）",
    ),
    "mass.gravity_times": (
        "gravity is multiplied by m: a = f/m + g (seen with m = {m})",
        "重力に m を掛けています：a = f/m + g（m = {m} で確認）",
    ),
    "constants.ok": (
        "{names} are set at the top, and the physics follows them",
        "{names} が冒頭で定義され、物理がそれに従う",
    ),
    "constants.missing": (
        "the file does not set {name} at the top as the template does (the checker changes it there to see that "
        "the physics follows)",
        "テンプレートのように冒頭で {name} を定義していません（チェッカーはそこを変えて、物理が従うか確かめます）",
    ),
    "constants.value": (
        "{name} = {value} in your file; the handout's {name} is {want}",
        "ファイルでは {name} = {value} です。資料では {name} = {want}",
    ),
    "constants.changed_failed": (
        "with its constants changed (k, c, m, l0 or h, g, dt) the file no longer runs, so the checker cannot see the "
        "physics follow them or measure a = f/m: {error}",
        "定数（k, c, m, l0 または h, g, dt）を変えるとファイルが動かなくなるため、物理が定数に従うか、a = f/m かを"
        "確かめられません：{error}",
    ),
    "constants.literal": (
        "{value} is written where {name} belongs: when the checker changed {name}, the physics did not follow",
        "{name} のところに {value} と直接書かれています：チェッカーが {name} を変えても、物理が変わりませんでした",
    ),
    # ---- the update ---------------------------------------------------------------------------------------
    "loop.ok": ("forces first, then moves", "力を先に、移動は後"),
    "loop.moved": (
        "points are moved inside the force loop, so later points feel forces from already-moved ones: compute "
        "every force first, then move every point (two loops)",
        "力のループの中で点を動かしているので、後の点が移動済みの点からの力を受けます：先にすべての力を計算し、"
        "それからすべての点を動かしてください（ループを2つに）",
    ),
    "update.half_missing": (
        "p moves by (v(t) + v(t+dt))·dt: the ½ is missing",
        "p が (v(t) + v(t+dt))·dt 動いています：½ が抜けています",
    ),
    "update.x_no_dt": (
        "p += v: dt is missing (p = p1 + v·dt)",
        "p += v になっています：dt が抜けています（p = p1 + v·dt）",
    ),
    "update.v_no_dt": (
        "v += a: dt is missing (v = v1 + a·dt)",
        "v += a になっています：dt が抜けています（v = v1 + a·dt）",
    ),
    "update.x_sign": (
        "p −= v·dt: the points move against their velocity (p = p1 + v·dt)",
        "p −= v·dt になっています：点が速度と逆向きに動きます（p = p1 + v·dt）",
    ),
    "update.v_sign": (
        "v −= a·dt: the velocity changes against the force (v = v1 + a·dt)",
        "v −= a·dt になっています：速度が力と逆向きに変化します（v = v1 + a·dt）",
    ),
    "update.x_dt_twice": ("p moves by v·dt²: dt is used twice", "p が v·dt² 動いています：dt を2回掛けています"),
    "update.v_dt_twice": ("v changes by a·dt²: dt is used twice", "v が a·dt² 変化しています：dt を2回掛けています"),
    "update.x_dt": (
        "p moves by v·{tau}; it should be v·dt with dt = {dt}",
        "p が v·{tau} 動いています。dt = {dt} で v·dt のはずです",
    ),
    "update.v_dt": (
        "v changes by a·{tau}; it should be a·dt with dt = {dt}",
        "v が a·{tau} 変化しています。dt = {dt} で a·dt のはずです",
    ),
    "update.gamma": (
        "p moves by v(t)·dt + {ratio}·Δv·dt: no method the checker knows (semi-implicit Euler: 1, forward Euler: "
        "0, Heun: ½)",
        "p が v(t)·dt + {ratio}·Δv·dt 動いています：知られた方法ではありません（半陰的オイラー法：1、前進オイラー法："
        "0、修正オイラー法：½）",
    ),
    "update.unknown": (
        "with your own forces, one frame matches no method the checker knows: {a} should be at {want} (the "
        "handout's update), found {got}",
        "あなたの力を使っても、1フレームがどの方法とも一致しません：{a} は（資料の更新なら）{want} のはずが {got} "
        "でした",
    ),
    "update.looped": (
        "semi-implicit Euler (but see: all forces before any point moves)",
        "半陰的オイラー法（ただし「すべての力を計算してから点を動かす」を参照）",
    ),
    "update.dt_value": (
        "your file steps dt = {dt}; the handout's dt = {want}",
        "ファイルの時間刻みは dt = {dt} です。資料では dt = {want}",
    ),
    "update.not.7.semi-implicit-euler": (
        "that is semi-implicit Euler: v was overwritten before averaging; keep v(t) and average it with "
        "v(t + dt) = v(t) + a(t)·dt",
        "それは半陰的オイラー法です：平均する前に v を上書きしています。v(t) を残し、v(t + dt) = v(t) + a(t)·dt と"
        "平均してください",
    ),
    "update.not.7.explicit-euler": (
        "that is forward Euler p += v(t)·dt; Heun averages v(t) and v(t + dt)",
        "それは前進オイラー法 p += v(t)·dt です。修正オイラー法は v(t) と v(t + dt) を平均します",
    ),
    "method.semi-implicit-euler": (
        "semi-implicit Euler: v = v1 + a·dt, then p = p1 + v·dt with the new v (the handout's code)",
        "半陰的オイラー法：v = v1 + a·dt、次に新しい v で p = p1 + v·dt（資料のコード）",
    ),
    "method.heun-seed": (
        "the handout's modified Euler (Heun) with a evaluated once, at t",
        "資料の修正オイラー法（ホイン法）、a は時刻 t で1回だけ評価",
    ),
    # ---- fixed points, trajectories, l = 0 ----------------------------------------------------------------
    "fixed.ok": ("fixed points stay, velocity 0", "固定点は動かず、速度は0"),
    "fixed.moved": (
        "a fixed (blue) point moved by {d}; fixed points do not move",
        "固定点（青）が {d} 動きました。固定点は動きません",
    ),
    "fixed.velocity": (
        "fixed points' velocity keeps integrating (it reached {s}): skip fixed points when updating velocity too; "
        "their velocity stays 0",
        "固定点の速度が積分され続けています（{s} に達しました）：速度の更新でも固定点を飛ばしてください。"
        "速度は0のままです",
    ),
    "fixed.stuck": (
        "{a} is free (fixed = 0) but never moves: decide with fixed[i], not with a fixed index",
        "{a} は固定されていない（fixed = 0）のに動きません：番号ではなく fixed[i] で判断してください",
    ),
    "trajectory.off": (
        "frame {f}: {a} should be at {want}, found {got}",
        "フレーム{f}：{a} は {want} のはずが {got} でした",
    ),
    "trajectory.ok": (
        "{method}, every frame within {tol} of the answer key",
        "{method}：全フレームで模範解答との差が {tol} 以内",
    ),
    "trajectory.ok.handout": (
        "{method}, every frame within {tol} of the answer key; p1's y stays within [{lo}, {hi}] (the handout's "
        "constants: [9.789, 50.211])",
        "{method}：全フレームで模範解答との差が {tol} 以内。p1 の y は [{lo}, {hi}] の範囲（資料の定数なら "
        "[9.789, 50.211]）",
    ),
    "meet.ok": ("two knots on top of each other stay finite", "2つの質点が重なっても有限のまま"),
    "meet.nan": (
        "NaN when two knots meet: e = (p1 − p0)/l divides by zero when l = 0; give no spring force then",
        "2つの質点が重なると NaN になります：l = 0 のとき e = (p1 − p0)/l はゼロ除算です。そのときはばねの力を0に",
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
        "資料の星形は半径80、原点中心、頂点 (0, 80) です。あなたのは半径 {r}、中心 {c}、頂点 {top}",
    ),
    "turn.moves_ok": ("it turns", "回っている"),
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
        "after one frame point 0 should be at {want}; found {got}",
        "1フレーム後、点0は {want} のはずが {got} でした",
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
    # ---- the checker itself -------------------------------------------------------------------------------
    "error.load": ("{path} does not load: {error}", "{path} を読み込めません：{error}"),
    "error.no_update": (
        "the file has no update(position, velocity, fixed) kernel",
        "ファイルに update(position, velocity, fixed) カーネルがありません",
    ),
    "error.silent": (
        "the check process ended without a word (it crashed?)",
        "チェック用のプロセスが何も返さずに終わりました（クラッシュ？）",
    ),
    "error.judge": ("the results could not be judged: {error}", "結果を判定できませんでした：{error}"),
    "error.output": ("output: {output}", "出力：{output}"),
    "problem.timeout": (
        "timed out after {s} s (an endless loop, or a kernel that never ends?)",
        "{s} 秒で時間切れ（無限ループ、または終わらないカーネル？）",
    ),
    "problem.killed": (
        "the check process was killed by {sig} (out of memory, or a crash in a kernel?)",
        "チェック用のプロセスが {sig} で強制終了しました（メモリ不足、またはカーネル内のクラッシュ？）",
    ),
    "problem.exit": (
        "the file exited with code {code} before the checks finished (sys.exit or os._exit?)",
        "チェックが終わる前にファイルが終了コード {code} で終了しました（sys.exit や os._exit？）",
    ),
    "problem.early": (
        "the file stopped the checks early (sys.exit or os._exit?)",
        "ファイルがチェックを途中で止めました（sys.exit や os._exit？）",
    ),
    "status.pass": ("PASS", "合格"),
    "status.fail": ("FAIL", "不合格"),
    "status.error": ("ERROR", "エラー"),
    "cli.unsandboxed": (
        "biyon check: warning: bwrap is missing or user namespaces are off (apt-get install bubblewrap); "
        "submissions run unsandboxed",
        "biyon check: 警告：bwrap がないか、ユーザー名前空間が使えません（apt-get install bubblewrap）。"
        "提出物はサンドボックスなしで実行されます",
    ),
    "cli.results": (
        "results: {out}/ (one .json per file, summary.csv)",
        "結果：{out}/（ファイルごとの .json と summary.csv）",
    ),
    "cli.interrupted_summary": (
        "interrupted: summary.csv written for the files checked so far ({n})",
        "中断しました：ここまでにチェックしたファイル（{n}個）の summary.csv を書きました",
    ),
    "cli.interrupted_nothing": ("interrupted: nothing written", "中断しました：何も書いていません"),
    "sandbox.bwrap": ("sandboxed (bwrap)", "サンドボックス内（bwrap）"),
    "sandbox.none": ("unsandboxed", "サンドボックスなし"),
}
M.update({f"method.{m.name}": m.note for m in REGISTRY if m.note})  # the integrator registry's notes


def say(key, lang="en", **params):
    """The message `key` in `lang`, with its placeholders filled (missing ones left empty)."""
    text = M[key][LANGS.index(lang)]
    if "{as_}" in text:
        params.setdefault("as_", f" (= {params['as']})" if params.get("as") else "")
    return text.format_map(_Blank(params))


class _Blank(dict):
    def __missing__(self, key):
        return ""


def default_lang(environ=None):
    """ja when LC_ALL, LC_MESSAGES or LANG (the first set) starts with ja, else en."""
    environ = os.environ if environ is None else environ
    for var in ("LC_ALL", "LC_MESSAGES", "LANG"):
        value = environ.get(var)
        if value:
            return "ja" if value.lower().startswith("ja") else "en"
    return "en"
