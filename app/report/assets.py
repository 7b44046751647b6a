"""The class report's inline style and script (app/report/page.py): the page needs no network, so they travel in it.
The script sorts the table, shows a cell's message, and draws each student's motion beside the answer key's."""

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
// motion views
const views=document.getElementById('views'), all=[];
let playing=true, tick=0;
function bounds(frames){let lo=[1e30,1e30,1e30],hi=[-1e30,-1e30,-1e30];
  frames.forEach(f=>f.forEach(p=>p.forEach((c,d)=>{if(c!==null){lo[d]=Math.min(lo[d],c);hi[d]=Math.max(hi[d],c);}})));
  return [lo,hi];}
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
  const v={cv,m,ref,yaw:0.5,pitch:0.35,dim:m.dim||2};
  const frames=(m.student||[]).concat(ref);
  v.b=bounds(frames.length?frames:[[[0,0,0]]]);
  let drag=null;
  cv.addEventListener('mousedown',e=>{drag=[e.clientX,e.clientY];});
  window.addEventListener('mouseup',()=>{drag=null;});
  window.addEventListener('mousemove',e=>{if(!drag||v.dim!==3)return;
    v.yaw+=(e.clientX-drag[0])*0.01;v.pitch+=(e.clientY-drag[1])*0.01;drag=[e.clientX,e.clientY];
    cv.dataset.yaw=v.yaw.toFixed(3);draw(v);});
  all.push(v);draw(v);
}
function project(v,p){
  const [lo,hi]=v.b, c=[0,1,2].map(d=>(lo[d]+hi[d])/2);
  let x=p[0]-c[0],y=p[1]-c[1],z=(p[2]||0)-c[2];
  if(v.dim===3){const cy=Math.cos(v.yaw),sy=Math.sin(v.yaw),cp=Math.cos(v.pitch),sp=Math.sin(v.pitch);
    const x1=cy*x+sy*z,z1=-sy*x+cy*z;const y1=cp*y-sp*z1;x=x1;y=y1;}
  const span=Math.max(hi[0]-lo[0],hi[1]-lo[1],v.dim===3?hi[2]-lo[2]:0,1e-9)*(v.dim===3?1.25:1.1);
  const sc=Math.min(v.cv.width,v.cv.height)/span;
  return [v.cv.width/2+x*sc, v.cv.height/2-y*sc];
}
function lines(v,g,frame,edges,colour){
  if(!frame)return;g.strokeStyle=colour;g.lineWidth=1.2;g.beginPath();
  edges.forEach(([a,b])=>{const p=frame[a],q=frame[b];if(!p||!q||p[0]===null||q[0]===null)return;
    const s=project(v,p),t=project(v,q);g.moveTo(s[0],s[1]);g.lineTo(t[0],t[1]);});g.stroke();
  g.fillStyle=colour;frame.forEach(p=>{if(p[0]===null)return;const s=project(v,p);g.fillRect(s[0]-1.5,s[1]-1.5,3,3);});
}
function draw(v){
  const g=v.cv.getContext('2d');g.fillStyle='#fff';g.fillRect(0,0,v.cv.width,v.cv.height);
  const n=Math.max(v.ref.length,(v.m.student||[]).length,1), f=tick%n;
  lines(v,g,v.ref[Math.min(f,v.ref.length-1)],v.m.edges||[],'#aaa');
  const st=v.m.student||[];lines(v,g,st[Math.min(f,st.length-1)],v.m.student_edges||v.m.edges||[],'#d9480f');
}
D.students.forEach(view);
const button=document.getElementById('playpause');
button.addEventListener('click',()=>{playing=!playing;button.textContent=playing?button.dataset.pause:button.dataset.play;});
setInterval(()=>{if(!playing)return;tick++;all.forEach(draw);},125);
})();
"""
