"""The checker's judgements of the mass and constants, the update and the fixed points (English, Japanese);
texts.py merges them."""

UPDATE = {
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
    "mass.unused.damper": (
        "the damper's force is not divided by m, though the springs' is: a = (fs + fd)/m + g (with m = {m} the "
        "damper did not weaken)",
        "ばねの力は m で割られていますが、ダンパーの力が割られていません：a = (fs + fd)/m + g（m = {m} にしても"
        "ダンパーが弱まりませんでした）",
    ),
    "mass.unused.springs": (
        "the springs' force is not divided by m, though the damper's is: a = (fs + fd)/m + g (with m = {m} the "
        "springs did not weaken)",
        "ダンパーの力は m で割られていますが、ばねの力が割られていません：a = (fs + fd)/m + g（m = {m} にしても"
        "ばねが弱まりませんでした）",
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
    "constants.rest_follows.segment": (
        "the springs' rest length (towards {towards}) does not follow {name}: with {name} = {value} it measured "
        "{rest}, and should be l0 = {want}",
        "{name} を {value} に変えると、ばね（{towards} 向き）の自然長は {rest} でした。l0 = {want} のはずです",
    ),
    "constants.rest_follows.structural": (
        "the structural springs' rest length ({towards}) does not follow {name}: with {name} = {value} it "
        "measured {rest}, and should be h = {want}",
        "{name} を {value} に変えると、構造ばね（{towards}）の自然長は {rest} でした。h = {want} のはずです",
    ),
    "constants.rest_follows.shear": (
        "the shear springs' rest length ({towards}) does not follow {name}: with {name} = {value} it measured "
        "{rest}, and should be √2·h = {want} (√2 times h, not the root of 2·h)",
        "{name} を {value} に変えると、せん断ばね（{towards}）の自然長は {rest} でした。√2·h = {want} のはずです"
        "（2·h の平方根ではなく、h の √2 倍）",
    ),
    "constants.rest_follows.bending": (
        "the bending springs' rest length ({towards}) does not follow {name}: with {name} = {value} it measured "
        "{rest}, and should be 2·h = {want}",
        "{name} を {value} に変えると、曲げばね（{towards}）の自然長は {rest} でした。2·h = {want} のはずです",
    ),
    # ---- the update ---------------------------------------------------------------------------------------
    "loop.ok": ("forces first, then moves", "力を先に、移動は後"),
    "loop.moved": (
        "points are moved inside the force loop, so later points feel forces from already-moved ones: compute "
        "every force first, then move every point (two loops)",
        "力のループの中で点を動かしているので、後の点が移動済みの点からの力を受けます：先にすべての力を計算し、"
        "それからすべての点を動かしてください（ループを2つに）",
    ),
    "loop.velocity": (
        "velocities are changed inside the force loop, so later points' dampers feel already-changed velocities: "
        "compute every force from the state at the start of the frame, then change velocities and move points",
        "力のループの中で速度を変えているので、後の点のダンパーが変わった後の速度を受けます：すべての力をフレーム"
        "の始めの状態から計算し、それから速度を変え、点を動かしてください",
    ),
    "loop.first": (
        "points are moved before the forces are computed, so the forces come from the moved state: compute every "
        "force from the state at the start of the frame first, then move the points",
        "力を計算する前に点を動かしているので、力が移動後の状態から求められています：先にフレームの始めの状態から"
        "すべての力を計算し、それから点を動かしてください",
    ),
    "update.half_missing": (
        "p moves by (v(t) + v(t+dt))·dt: the ½ is missing",
        "p が (v(t) + v(t+dt))·dt 動いています：½ が抜けています",
    ),
    "update.x_no_dt": (
        "p += v: dt is missing (p = p1 + v·dt)",
        "p += v になっています：dt が抜けています（p = p1 + v·dt）",
    ),
    "update.v_forgotten": (
        "v = a·dt replaces the velocity: the old v1 is lost every frame; it should be v = v1 + a·dt (measured: "
        "Δv/dt = a − v1/dt, the whole old velocity taken away)",
        "v = a·dt で速度を置き換えています：前の v1 が毎フレーム消えます。v = v1 + a·dt のはずです"
        "（測定：Δv/dt = a − v1/dt、前の速度がそっくり引かれています）",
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
        "with this file's own forces, one frame matches no method the checker knows: {a} should be at {want} (the "
        "handout's update), found {got}",
        "このファイルの力を使っても、1フレームがどの方法とも一致しません：{a} は（資料の更新なら）{want} のはずが "
        "{got} でした",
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
    "fixed.held_moved": (
        "a knot held by the mouse (fixed = 2) moved by {d}: a knot is free only when fixed[i] == 0 (the mouse writes "
        "2 while it holds a knot, a right click 1)",
        "マウスでつかんだ質点（fixed = 2）が {d} 動きました：自由なのは fixed[i] == 0 のときだけです（マウスは"
        "つかんでいる間 2 を、右クリックは 1 を書きます）",
    ),
    "fixed.held_moved.one_minus": (
        "a knot held by the mouse (fixed = 2) moved by {d}: a knot is free only when fixed[i] == 0 (the mouse writes "
        "2, so 1 − fixed[i] moves it backwards)",
        "マウスでつかんだ質点（fixed = 2）が {d} 動きました：自由なのは fixed[i] == 0 のときだけです（マウスは 2 を"
        "書くので、1 − fixed[i] では逆向きに動きます）",
    ),
    "fixed.stuck": (
        "{a} is free (fixed = 0) but never moves: decide with fixed[i], not with a fixed index",
        "{a} は固定されていない（fixed = 0）のに動きません：番号ではなく fixed[i] で判断してください",
    ),
    # ---- behaviour: every situation against the answer key -------------------------------------------------
    "behaviour.ok": (
        "{method}, within {tol} of the answer key in all {count} situations: random states, knots fixed and held "
        "by the mouse (fixed = 2), {frames} frames from the start, the constants changed all together and one at a "
        "time{resized}",
        "{method}：{count}通りの状況すべてで模範解答との差が {tol} 以内（ランダムな状態、固定した質点とマウスで"
        "つかんだ質点（fixed = 2）、初期状態から{frames}フレーム、定数をまとめて変えた場合と一つずつ変えた"
        "場合{resized}）",
    ),
    "behaviour.ok.handout": (
        "{method}, within {tol} of the answer key in all {count} situations; p1's y stays within [{lo}, {hi}] (the "
        "handout's constants: [9.789, 50.211])",
        "{method}：{count}通りの状況すべてで模範解答との差が {tol} 以内。p1 の y は [{lo}, {hi}] の範囲（資料の"
        "定数なら [9.789, 50.211]）",
    ),
    "behaviour.resized": (", and a {ni}×{nj} net", "、{ni}×{nj} の網"),
    "behaviour.off": (
        "{where}: after frame {f}, {a}'s {quantity} should be {want}, found {got}",
        "{where}：{f}フレーム目のあと、{a} の{quantity}は {want} のはずが {got} でした",
    ),
    "behaviour.raised": ("{where}: update() raised {error}", "{where}：update() でエラー {error}"),
    "behaviour.position": ("position", "位置"),
    "behaviour.velocity": ("velocity", "速度"),
    "behaviour.where.random": ("from a random state", "ランダムな状態から"),
    "behaviour.where.edge": ("from a state near the window's edge", "ウィンドウの端近くの状態から"),
    "behaviour.where.low": (
        "from a state hanging low, at the bottom of its swing",
        "振れの最下点近く、低く垂れ下がった状態から",
    ),
    "behaviour.where.held": (
        "from a random state with knots fixed (fixed = 1) and held by the mouse (fixed = 2), {frames} frames",
        "固定した質点（fixed = 1）とマウスでつかんだ質点（fixed = 2）のあるランダムな状態から{frames}フレーム",
    ),
    "behaviour.where.close": (
        "from two knots very close together (l = 2 % of the rest length)",
        "2つの質点がとても近いとき（l は自然長の 2 %）",
    ),
    "behaviour.where.start": ("{frames} frames from the start", "初期状態から{frames}フレーム"),
    "behaviour.where.changed": (
        "with the constants changed ({values}; dt = {dt})",
        "定数を変えたとき（{values}、dt = {dt}）",
    ),
    "behaviour.where.alone": (
        "with {name} alone changed to {value} (the other constants as written)",
        "{name} だけを {value} に変えたとき（ほかの定数はそのまま）",
    ),
    "behaviour.where.longer": (
        "on a chain of {n} points (position with {n} points; the handout's has 6)",
        "{n} 点の鎖で（position が {n} 点；課題の鎖は 6 点）",
    ),
    "behaviour.where.resized": (
        "on a {ni}×{nj} net (NI = {ni}, NJ = {nj})",
        "{ni}×{nj} の網で（NI = {ni}、NJ = {nj}）",
    ),
    "meet.ok": ("two knots on top of each other stay finite", "2つの質点が重なっても有限のまま"),
    "meet.damper": (
        "when two knots meet (l = 0) their damper stops: with p2 on p1 and moving at {w}, p1's acceleration "
        "Δv/dt should change by {want}, and changes by {got}; at l = 0 only the spring's direction e is "
        "undefined, and the damper −c·(v1 − v0) needs none",
        "2つの質点が重なる（l = 0）とダンパーが止まります：p2 が p1 に重なって {w} で動くとき、p1 の加速度 Δv/dt は "
        "{want} 変わるはずが、{got} 変わっています。l = 0 で決まらないのはばねの向き e だけで、ダンパー "
        "−c·(v1 − v0) には向きがいりません",
    ),
    "meet.nan": (
        "NaN when two knots meet: e = (p1 − p0)/l divides by zero when l = 0; give no spring force then",
        "2つの質点が重なると NaN になります：l = 0 のとき e = (p1 − p0)/l はゼロ除算です。そのときはばねの力を0に",
    ),
}
