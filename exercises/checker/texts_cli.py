"""The checker's own messages: a file that does not load or run, the command line, the sandbox (English,
Japanese); texts.py merges them."""

CLI = {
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
    "problem.crashed": (
        "the file crashed the check process ({sig}): on the CPU Taichi checks no index, so a field read or written "
        "outside its shape (a negative index, one past the end) reaches memory that is not the field's",
        "ファイルがチェック用のプロセスをクラッシュさせました（{sig}）：CPU では Taichi は添字を確かめないので、"
        "フィールドの範囲外（負の添字や末尾の次）を読み書きすると、フィールドのものではないメモリに触れます",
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
        "biyon check: note: no sandbox here (bubblewrap is missing or user namespaces are off): the file runs as a "
        "plain child process, with the timeout",
        "biyon check: 注意：ここではサンドボックスが使えません（bubblewrap がないか、ユーザー名前空間が無効です）。"
        "ファイルは時間制限つきの普通の子プロセスとして実行されます",
    ),
    "cli.folder_needs_sandbox": (
        "folder: other people's files run only in the sandbox, and bubblewrap cannot run here; allowed: install "
        "bubblewrap (Linux), or give --no-sandbox to run them as plain child processes",
        "フォルダ：他の人のファイルはサンドボックス内でのみ実行しますが、ここでは bubblewrap が使えません。"
        "bubblewrap を入れる（Linux）か、--no-sandbox を付けて普通の子プロセスとして実行してください",
    ),
    "cli.results": (
        "results: {out}/ (one .json per file, summary.csv)",
        "結果：{out}/（ファイルごとの .json と summary.csv）",
    ),
    "cli.interrupted_summary": (
        "interrupted: the results were left as they were; the {n} files checked so far, with their summary.csv, "
        "are in {out}",
        "中断しました：結果フォルダはそのままです。ここまでにチェックした {n} 個のファイルの結果と summary.csv は "
        "{out} にあります",
    ),
    "cli.report": ("report: {path}", "レポート：{path}"),
    "cli.interrupted_nothing": ("interrupted: nothing written", "中断しました：何も書いていません"),
    "sandbox.bwrap": ("sandboxed (bwrap)", "サンドボックス内（bwrap）"),
    "sandbox.none": ("unsandboxed", "サンドボックスなし"),
}
