"""The class report's inline style and script (app/report/page.py): the page needs no network, so they travel in it.
The script sorts the table, shows a cell's message, and draws each student's motion beside the answer key's with the
replay page's replayer (app/replay/script.py REPLAYER, put in the page before SCRIPT): one replayer, not two."""

CSS = """
body{font:14px/1.45 system-ui,sans-serif;margin:24px;color:#222;max-width:1200px}
h1{font-size:22px}h2{font-size:18px;margin-top:28px;border-bottom:1px solid #ddd}h3{font-size:15px}
.meta,.hint{color:#666}.counts .count{display:inline-block;margin-right:18px;font-size:18px;font-weight:600}
.pass{color:#1a7f37}.fail{color:#b35900}.error{color:#c62828}
.bar{display:flex;align-items:center;gap:8px;margin:3px 0}.bar .label{width:420px;overflow:hidden;
text-overflow:ellipsis;white-space:nowrap}.track{flex:1;background:#eee;height:14px;border-radius:3px}
.fill{display:block;height:14px;background:#3b82f6;border-radius:3px}.pct{width:110px;text-align:right}
.group{margin:8px 0;padding:6px 10px;background:#fff7ed;border-left:4px solid #f59e0b}.who{color:#555;font-size:13px}
.scroll{overflow-x:auto}table{border-collapse:collapse}th,td{border:1px solid #ddd;padding:3px 6px;text-align:left}
th{cursor:pointer;background:#f6f6f6}td.cell{width:22px;text-align:center;cursor:pointer}
td.cell.pass{background:#dcfce7}td.cell.fail{background:#ffedd5}td.cell.error{background:#fee2e2}
#detail{white-space:pre-wrap;background:#f6f6f6;padding:8px;min-height:1.5em}
#views{display:flex;flex-wrap:wrap;gap:12px}.view{width:230px}.view canvas{border:1px solid #ddd;cursor:grab}
.view .err{color:#c62828;font-size:12px;white-space:pre-wrap}
.side{display:flex;gap:8px}.group svg{float:right;margin-left:10px}.group{overflow:hidden}
.repair{color:#5b21b6;font-size:13px}
.side pre{flex:1;overflow:auto;max-height:320px;background:#f6f6f6;padding:6px;font-size:12px}
"""

SCRIPT = r"""
(function(){
const D=DATA, cols=D.columns, L=D.labels;
const tbody=document.querySelector('#grid tbody'), detail=document.getElementById('detail');
const counter=document.getElementById('counter');  // the shrunk counterexample's SVG (app/report/counterexample.py)
function row(s){
  const tr=document.createElement('tr');
  const td=(t,c)=>{const e=document.createElement('td');e.textContent=t;if(c)e.className=c;tr.appendChild(e);return e;};
  td(s.file);td(s.time);td(L[s.status],s.status).dataset.status=s.status;td(s.score+' / '+s.max);
  cols.forEach(([id,name],i)=>{
    const c=s.cells[id];const st=c?c[0]:(s.status==='error'?'error':'');
    const e=td(st?(st==='pass'?'\u2713':st==='fail'?'\u2717':'!'):'', 'cell '+st);
    e.dataset.item=id;e.title=name;
    e.addEventListener('click',()=>{detail.textContent=s.file+' \u2014 '+name+'\n'+(c?c[1]:s.message)+
      ((id===s.counter_item&&s.repair)?'\n\n'+s.repair:'');
      counter.innerHTML=(id===s.counter_item&&s.counter)?s.counter:'';});
  });
  tr.dataset.file=s.file;tr.dataset.time=s.time;tr.dataset.status=s.status;tr.dataset.score=s.score;
  cols.forEach(([id],i)=>{const c=s.cells[id];tr.dataset['c'+i]=c?c[0]:'';});
  return tr;
}
D.students.forEach(s=>tbody.appendChild(row(s)));
let sortKey=null,asc=true;
document.querySelectorAll('#grid th').forEach(th=>th.addEventListener('click',()=>{
  const k=th.dataset.key;asc=(sortKey===k)?!asc:true;sortKey=k;
  const rows=[...tbody.children];
  rows.sort((a,b)=>{let x=a.dataset[k],y=b.dataset[k];
    if(k==='score'){x=+x;y=+y;return asc?x-y:y-x;}
    return asc?String(x).localeCompare(String(y)):String(y).localeCompare(String(x));});
  rows.forEach(r=>tbody.appendChild(r));
}));
// motion views: the replay page's replayer (app/replay/script.py), the answer key grey under the file's colour
const views=document.getElementById('views'), all=[], R=BiyonReplay;
let playing=true, tick=0;
function view(s){
  const box=document.createElement('div');box.className='view';
  const cv=document.createElement('canvas');cv.width=230;cv.height=190;cv.dataset.file=s.file;
  const cap=document.createElement('div');cap.textContent=s.file+' \u2014 '+L[s.status];cap.className=s.status;
  box.appendChild(cv);box.appendChild(cap);
  const m=s.motion||{}, ref=D.reference||[];
  if(m.error||!m.student||!m.student.length){const e=document.createElement('div');e.className='err';
    e.textContent=m.error||s.message||'';box.appendChild(e);}
  views.appendChild(box);
  if(s.status==='error'){cv.remove();return;}
  const key=R.listed(ref,m.edges||[],'#aaa'),mine=R.listed(m.student||[],m.student_edges||m.edges||[],'#d9480f');
  const v=new R.View(cv,[key,mine]);
  v.count=Math.max(...v.layers.map(l=>l.count),1);  // the longer of the two sets the loop
  all.push(v);v.draw(0);
}
D.students.forEach(view);
const button=document.getElementById('playpause');
button.addEventListener('click',()=>{playing=!playing;button.textContent=playing?button.dataset.pause:button.dataset.play;});
setInterval(()=>{if(!playing)return;tick++;all.forEach(v=>v.draw(tick%v.count));},125);
})();
"""
