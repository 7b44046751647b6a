"""The one replayer (REPLAYER): it decodes a run packed by pack.py (or the class report's lists of frames) and
draws it on a canvas, a 3D net turned by a drag, a 2D scene flat, the drape's sphere, springs coloured by stretch.
The replay page's controls (PLAYER) and the class report's motion views (app/report/assets.py) both draw with it.
"""

CSS = """
body{font:14px/1.45 system-ui,sans-serif;margin:20px;color:#222}h1{font-size:20px;margin:0 0 4px}
.meta{color:#666;margin:0 0 10px}.stage{display:flex;flex-wrap:wrap;gap:14px;align-items:flex-start}
.run{display:flex;flex-direction:column}.run canvas{border:1px solid #ddd;cursor:grab}.run .name{font-weight:600}
#energy{border:1px solid #ddd}.controls{display:flex;flex-wrap:wrap;gap:12px;align-items:center;margin:10px 0}
#time{width:320px}#counter{font-variant-numeric:tabular-nums;min-width:230px}
"""

REPLAYER = r"""
window.BiyonReplay=(function(){
function bytes(b64){const s=atob(b64),u=new Uint8Array(s.length);for(let i=0;i<s.length;i++)u[i]=s.charCodeAt(i);
  return u.buffer;}
// a run packed by app/replay/pack.py: int16 coordinates in the run's box, decoded one frame at a time
function packed(r){
  const q=new Int16Array(bytes(r.q)),d=r.dim,n=r.knots.length,per=n*d,lo=[0,0,0],hi=[0,0,0];
  for(let c=0;c<d;c++){lo[c]=r.lo[c];hi[c]=r.lo[c]+65534*r.step[c];}
  return {dim:d,n,count:per?q.length/per:0,lines:r.lines,rest:r.rest,colour:r.colour,fixed:r.fixed||[],lo,hi,
    energy:r.energy?new Float32Array(bytes(r.energy)):null,
    at(f){const o=new Float64Array(n*3),b=f*per;
      for(let i=0;i<n;i++)for(let c=0;c<d;c++){const v=q[b+i*d+c];
        o[i*3+c]=v===-32768?NaN:r.lo[c]+(v+32767)*r.step[c];}
      return o;}};
}
// frames as lists [frame][knot][coordinate], null where not finite (the class report's motion)
function listed(frames,lines,colour){
  const n=frames.length?frames[0].length:0,lo=[1e30,1e30,1e30],hi=[-1e30,-1e30,-1e30];let d=2;
  frames.forEach(f=>f.forEach(p=>{d=Math.max(d,p.length);
    p.forEach((c,k)=>{if(c!==null){lo[k]=Math.min(lo[k],c);hi[k]=Math.max(hi[k],c);}});}));
  for(let k=0;k<3;k++)if(lo[k]>hi[k]){lo[k]=0;hi[k]=0;}
  return {dim:d,n,count:frames.length,lines,rest:null,colour,fixed:[],lo,hi,energy:null,
    at(f){const o=new Float64Array(n*3);
      (frames[f]||[]).forEach((p,i)=>{for(let c=0;c<3;c++){const v=p[c];o[i*3+c]=v===null?NaN:(v===undefined?0:v);}});
      return o;}};
}
// red when a spring is longer than its rest length, blue when shorter, full colour at ±10 %
function stretchColour(r){const s=Math.max(-1,Math.min(1,(r-1)/0.1)),a=Math.abs(s);
  return s>=0?`rgb(${150+105*a|0},${150-120*a|0},${150-120*a|0})`:`rgb(${150-120*a|0},${150-120*a|0},${150+105*a|0})`;}
function View(cv,layers,opt){
  opt=opt||{};this.cv=cv;this.layers=layers;this.sphere=opt.sphere||null;this.onturn=opt.onturn||null;
  this.dim=Math.max(2,...layers.map(l=>l.dim));this.stretch=false;this.frame=0;
  this.yaw=this.dim===3?0.5:0;this.pitch=this.dim===3?0.35:0;
  const lo=[1e30,1e30,1e30],hi=[-1e30,-1e30,-1e30],s=this.sphere;
  layers.forEach(l=>{for(let c=0;c<3;c++){lo[c]=Math.min(lo[c],l.lo[c]);hi[c]=Math.max(hi[c],l.hi[c]);}});
  if(s)for(let c=0;c<3;c++){lo[c]=Math.min(lo[c],s[c]-s[3]);hi[c]=Math.max(hi[c],s[c]+s[3]);}
  for(let c=0;c<3;c++)if(lo[c]>hi[c]){lo[c]=0;hi[c]=0;}
  this.centre=[0,1,2].map(c=>(lo[c]+hi[c])/2);
  // a turned 3D box needs room for its diagonal; a flat scene only a margin
  this.span=Math.max(hi[0]-lo[0],hi[1]-lo[1],this.dim===3?hi[2]-lo[2]:0,1e-9)*(this.dim===3?1.3:1.1);
  // pointer events: a mouse's drag and a finger's on a tablet alike (touch-action none keeps the page still)
  let drag=null;const v=this;cv.style.touchAction='none';
  cv.addEventListener('pointerdown',e=>{drag=[e.clientX,e.clientY];e.preventDefault();});
  window.addEventListener('pointerup',()=>{drag=null;});
  window.addEventListener('pointermove',e=>{if(!drag||v.dim!==3)return;
    v.turn((e.clientX-drag[0])*0.01,(e.clientY-drag[1])*0.01);drag=[e.clientX,e.clientY];});
}
View.prototype.turn=function(dyaw,dpitch){
  this.yaw+=dyaw;this.pitch=Math.max(-1.5,Math.min(1.5,this.pitch+dpitch));
  this.cv.dataset.yaw=this.yaw.toFixed(3);if(this.onturn)this.onturn(this);this.draw(this.frame);};
View.prototype.screen=function(x,y,z){
  const c=this.centre;x-=c[0];y-=c[1];z=(z||0)-c[2];
  if(this.dim===3){const cy=Math.cos(this.yaw),sy=Math.sin(this.yaw),cp=Math.cos(this.pitch),sp=Math.sin(this.pitch);
    const x1=cy*x+sy*z,z1=-sy*x+cy*z;y=cp*y-sp*z1;x=x1;}
  const sc=Math.min(this.cv.width,this.cv.height)/this.span;
  return [this.cv.width/2+x*sc,this.cv.height/2-y*sc];};
View.prototype.draw=function(f){
  this.frame=f;const g=this.cv.getContext('2d'),W=this.cv.width,H=this.cv.height,s=this.sphere;
  g.fillStyle='#fff';g.fillRect(0,0,W,H);
  if(s){const p=this.screen(s[0],s[1],s[2]);g.fillStyle='#d5deea';g.beginPath();
    g.arc(p[0],p[1],s[3]*Math.min(W,H)/this.span,0,2*Math.PI);g.fill();}
  this.layers.forEach(l=>{
    if(!l.count)return;const x=l.at(Math.min(f,l.count-1)),P=[];
    for(let i=0;i<l.n;i++){const a=x[i*3],b=x[i*3+1],c=x[i*3+2];
      P.push(isFinite(a)&&isFinite(b)&&isFinite(c)?this.screen(a,b,c):null);}
    g.lineWidth=1.2;g.strokeStyle=l.colour;g.beginPath();
    l.lines.forEach(([a,b],k)=>{const p=P[a],q=P[b];if(!p||!q)return;
      if(this.stretch&&l.rest&&l.rest[k]>0){  // one stroke a spring, in its stretch's colour
        const len=Math.hypot(x[a*3]-x[b*3],x[a*3+1]-x[b*3+1],x[a*3+2]-x[b*3+2]);
        g.stroke();g.beginPath();g.strokeStyle=stretchColour(len/l.rest[k]);g.moveTo(p[0],p[1]);g.lineTo(q[0],q[1]);
        g.stroke();g.beginPath();g.strokeStyle=l.colour;return;}
      g.moveTo(p[0],p[1]);g.lineTo(q[0],q[1]);});
    g.stroke();g.fillStyle=l.colour;P.forEach(p=>{if(p)g.fillRect(p[0]-1.5,p[1]-1.5,3,3);});
    g.fillStyle='#1d4ed8';l.fixed.forEach(i=>{const p=P[i];if(p)g.fillRect(p[0]-2.5,p[1]-2.5,5,5);});
  });
};
return {packed,listed,View,stretchColour};
})();
"""

PLAYER = r"""
(function(){
const D=REPLAY,R=BiyonReplay,runs=D.runs.map(R.packed),count=Math.max(...runs.map(r=>r.count)),frameDt=D.dt*D.stride;
const $=id=>document.getElementById(id);
const views=runs.map((r,i)=>new R.View($('view'+i),[r],{sphere:D.sphere,onturn:turned}));
function turned(v){views.forEach(w=>{if(w!==v){w.yaw=v.yaw;w.pitch=v.pitch;w.draw(w.frame);}});}  // turn together
const slider=$('time'),play=$('play'),speed=$('speed'),stretch=$('stretch'),counter=$('counter'),chart=$('energy');
slider.max=count-1;
let frame=0,playing=false,clock=0,last=null;
const E=runs.map(r=>r.energy),lo=Math.min(...E.map(e=>Math.min(...e))),hi=Math.max(...E.map(e=>Math.max(...e)));
function energy(f){  // every run's energy over the frames, one chart, a cursor at frame f
  const g=chart.getContext('2d'),W=chart.width,H=chart.height,pad=28,left=64,span=(hi-lo)||1;
  const X=i=>left+(W-left-pad)*i/Math.max(count-1,1),Y=e=>H-pad-(H-2*pad)*(e-lo)/span;
  g.fillStyle='#fff';g.fillRect(0,0,W,H);g.strokeStyle='#ccc';g.strokeRect(left,pad,W-left-pad,H-2*pad);
  g.fillStyle='#555';g.font='11px sans-serif';g.fillText('energy',left,pad-8);
  g.fillText(hi.toPrecision(4),2,pad+4);g.fillText(lo.toPrecision(4),2,H-pad);
  g.fillText('t = '+((count-1)*frameDt).toFixed(2)+' s',W-pad-60,H-8);
  E.forEach((e,k)=>{g.strokeStyle=runs[k].colour;g.lineWidth=1.5;g.beginPath();
    e.forEach((v,i)=>i?g.lineTo(X(i),Y(v)):g.moveTo(X(i),Y(v)));g.stroke();});
  g.strokeStyle='#111';g.beginPath();g.moveTo(X(f),pad);g.lineTo(X(f),H-pad);g.stroke();
}
function show(f){
  frame=f;slider.value=f;
  counter.textContent='frame '+f+' / '+(count-1)+' \u00b7 t = '+(f*frameDt).toFixed(3)+' s';
  views.forEach(v=>v.draw(f));energy(f);api.drawn=f;
}
function tick(now){
  if(!playing){last=null;return;}
  if(last!==null)clock+=(now-last)/1000*(+speed.value);last=now;
  if(clock>(count-1)*frameDt+1e-9)clock=0;  // loop
  const f=Math.min(count-1,Math.floor(clock/frameDt+1e-6));if(f!==frame)show(f);
  requestAnimationFrame(tick);
}
play.addEventListener('click',()=>{playing=!playing;play.textContent=playing?'pause':'play';
  if(playing)requestAnimationFrame(tick);});
slider.addEventListener('input',()=>{const f=+slider.value;clock=f*frameDt;show(f);});
stretch.addEventListener('change',()=>{views.forEach(v=>{v.stretch=stretch.checked;v.draw(frame);});});
const api=window.replay={
  count,stride:D.stride,drawn:-1,
  frame:()=>frame,playing:()=>playing,yaw:(r=0)=>views[r].yaw,
  traceFrame:f=>f*D.stride,
  knots:(r=0)=>D.runs[r].knots,
  precision:(r=0)=>D.runs[r].step.map(s=>s/2),
  positions(f,r=0){const x=runs[r].at(f),d=runs[r].dim,out=[];
    for(let i=0;i<runs[r].n;i++)out.push(Array.from(x.subarray(i*3,i*3+d)));return out;},
  screen(f,i,r=0){const x=runs[r].at(f);return views[r].screen(x[i*3],x[i*3+1],x[i*3+2]);},  // knot i of frame f
  project:(p,r=0)=>views[r].screen(p[0],p[1],p[2]||0),  // a point of the trace, where view r draws it
  pixel(x,y,r=0){return Array.from(views[r].cv.getContext('2d').getImageData(Math.floor(x),Math.floor(y),1,1).data);},
  setFrame(f){clock=f*frameDt;show(f);},
};
show(0);
})();
"""
