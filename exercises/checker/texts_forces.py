"""The checker's judgements of the springs, gravity and the damper (English, Japanese): merged by texts.py."""

FORCES = {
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
    "spring.end": (
        "{a}, an end point, feels no spring (the one to {b}), while {other}, the other end, feels its own",
        "端の点 {a} にばね（{b} とのばね）の力がかかっていません。もう一方の端 {other} は受けています",
    ),
    "spring.ends": (
        "the end points feel no spring: position[0] feels the spring to position[1], and position[points − 1] "
        "the one to position[points − 2]",
        "両端の点にばねの力がかかっていません：position[0] は position[1] とのばね、position[points − 1] は "
        "position[points − 2] とのばねの力を受けます",
    ),
    "spring.missing_axis.structural": (
        "there are no structural springs along {dirs}: neither end of such a spring feels it",
        "{dirs} 方向の構造ばねがありません：そのばねの両端のどちらにも力がかかっていません",
    ),
    "spring.missing_axis.shear": (
        "there are no shear springs along {dirs}: neither end of such a spring feels it",
        "{dirs} 方向のせん断ばねがありません：そのばねの両端のどちらにも力がかかっていません",
    ),
    "spring.missing_axis.bending": (
        "there are no bending springs along {dirs}: neither end of such a spring feels it",
        "{dirs} 方向の曲げばねがありません：そのばねの両端のどちらにも力がかかっていません",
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
    "spring.k_rest": (
        "the force between {a} and {b} behaves as a spring with k = {k} and rest length {rest}, where the handout "
        "has k = {want} and l0 = {l0} (any term along p1 − p0 adds to it)",
        "{a} と {b} の間の力が k = {k}、自然長 {rest} のばねとして働いています（資料では k = {want}、l0 = {l0}。"
        "p1 − p0 に沿った項はすべてここに加わります）",
    ),
    "spring.k.by_degree": (
        "a knot between {n} springs does not feel their sum: the spring between {a} and {b} behaves as k = {k}, "
        "though at {one}, which has one spring, k is the handout's {want}; add every spring's force in full",
        "{n}本のばねにつながる質点が、ばねの力の和を受けていません：{a} と {b} の間のばねは k = {k} として働き"
        "ますが、ばねが1本の {one} では資料どおり k = {want} です。各ばねの力をそのまま足してください",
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
    "scaled": (
        "{term} is {how}: it measures {at0} at dt = {dt0} and {at1} at dt = {dt1}, where it should be {want} at "
        "every dt (at the written dt = {dt} it is {written}){more}",
        "{term} に{how}：dt = {dt0} で {at0}、dt = {dt1} で {at1} と測定されました。どの dt でも {want} のはずです"
        "（書かれた dt = {dt} では {written}）{more}",
    ),
    "scaled.more": ("; without its dt: {said}", "。dt を除いても：{said}"),
    "scaled.term.gravity": ("gravity g", "重力 g"),
    "scaled.term.damper": ("the damper's c", "ダンパーの c"),
    "scaled.term.spring": ("the spring's k", "ばねの k"),
    "scaled.power.1": ("multiplied by dt", "dt が掛かっています"),
    "scaled.power.2": ("multiplied by dt²", "dt² が掛かっています"),
    "scaled.power.0.5": ("multiplied by √dt", "√dt が掛かっています"),
    "scaled.power.-1": ("divided by dt", "dt で割られています"),
    "scaled.power.-2": ("divided by dt²", "dt² で割られています"),
    "scaled.power.-0.5": ("divided by √dt", "√dt で割られています"),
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
        "ばね方向に射影したダンパー、c = {c}：正解として受け付けます",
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
    "forces.memory": (
        "update() remembers an earlier call: the same state gave another frame when it came again. Something is "
        "kept from one call to the next: an acc summed with += and never reset, or a velocity or position kept in "
        "a field or variable of the file's own",
        "update() が前の呼び出しを覚えています：同じ状態からもう一度動かすと、違う結果になりました。呼び出しを"
        "またいで何かが残っています：+= で足して作り直さない acc、あるいはファイル自身のフィールドや変数に"
        "とっておいた速度や位置",
    ),
    "forces.whole": (
        "the forces come out in whole numbers ({a}: {value}): is acc, or a sum, an integer (ti.i32, 0 in place of "
        "0.0)?",
        "力が整数になっています（{a}：{value}）：acc や和を整数（ti.i32、0.0 でなく 0）にしていませんか？",
    ),
    "forces.partner": (
        "{a} feels a force from {b}, which task {task} has no spring to: check which neighbours the loop visits "
        "and their indices",
        "{a} が {b} から力を受けていますが、課題{task}ではその間にばねはありません：ループがどの隣を訪ねるか、その"
        "番号を確かめてください",
    ),
    "forces.none": (
        "update() moves the points but never changes their velocity, so no force acts: each free point needs "
        "velocity[i] += acc[i] * dt, with acc[i] = f / m computed before it",
        "update() で点は動きますが速度が変わらないため、どの力も働いていません：自由な点ごとに、先に "
        "acc[i] = f / m を求めてから velocity[i] += acc[i] * dt としてください",
    ),
    "forces.position": (
        "the forces change when every knot is moved by the same vector (most at {a}): a spring's force depends only "
        "on d = p1 − p0, not on where the two knots are",
        "すべての質点を同じだけ平行移動すると力が変わります（{a} で最大）：ばねの力は d = p1 − p0 だけで決まり、"
        "点の位置そのものにはよらないはずです",
    ),
    "forces.ends": (
        "{a}'s forces are off, and only at the chain's ends, where a neighbour's index would run past the end: check "
        "each bound before its index (i > 0 before position[i − 1], i < n − 1 before position[i + 1])",
        "鎖の端の点（{a}）だけ力が合いません：隣の番号が端を越えています。添字の前の条件を確かめてください"
        "（position[i − 1] の前に i > 0、position[i + 1] の前に i < n − 1）",
    ),
    "forces.edges": (
        "{a}'s forces are off, and only near the net's edges, where a spring would reach outside the net: check the "
        "bounds before each neighbour's index (0 <= ii < NI and 0 <= jj < NJ)",
        "網の縁に近い質点（{a} など）だけ力が合いません：ばねが網の外に届いています。隣の番号を使う前の条件を確かめて"
        "ください（0 <= ii < NI かつ 0 <= jj < NJ）",
    ),
    "forces.unexplained": (
        "{a}'s forces are not a sum of the task's spring, damper and gravity terms ({res} of them left unexplained "
        "by the best such sum), so no single term can be named",
        "{a} の力が、この課題のばね・ダンパー・重力の項の和になっていません（最もよく合う和でも {res} が残ります）。"
        "そのため、どの項が違うとは言えません",
    ),
}
