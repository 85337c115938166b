import re, sys, numpy as np
pat=re.compile(r'^(\S+ \d+ km/h \S+ \d+ km/h off \S+ m (\S+)x): default (\S+) (\S+) \[(\S+)\] (\S+) s \| reference (\S+) (\S+) \[(\S+)\] (\S+) s')
def load(fn):
    d={}
    for line in open(fn):
        m=pat.match(line)
        if m: d[m.group(1)]=dict(ratio=float(m.group(2)),ok=m.group(3)=='success',f=float(m.group(4)),src=m.group(5),t=float(m.group(6)),rok=m.group(7)=='success',rf=float(m.group(8)),rsrc=m.group(9))
    return d
def best(runs):  # runs: list of (ok,f)
    ok=[r for r in runs if r[0]]
    if ok: return (True,min(f for _,f in ok))
    return (False,min(f for _,f in runs))
def report(name, files):
    ds=[load(f) for f in files]
    keys=ds[0].keys()
    gaps=[]; succ={'1.2-1.5':[0,0],'1.5-2.0':[0,0],'2.0-3.0':[0,0]}; t=[]
    for k in keys:
        ok,f=best([(d[k]['ok'],d[k]['f']) for d in ds])
        r=ds[0][k]
        t.append(sum(d[k]['t'] for d in ds))
        b='1.2-1.5' if r['ratio']<1.5 else '1.5-2.0' if r['ratio']<2.0 else '2.0-3.0'
        succ[b][0]+=ok; succ[b][1]+=1
        if not (ok or r['rok']): continue
        fullbrake = all(d[k]['src'].startswith('full-brake') for d in ds) and r['rsrc'].startswith('full-brake')
        if fullbrake: continue
        if ok and r['rok']: fb=min(f,r['rf'])
        elif ok: fb=f
        else: fb=r['rf']
        g = (f-fb)/fb if ok else np.inf
        gaps.append(g)
    g=np.array(gaps)
    print(f"{name}: swerves {len(g)} median {100*np.median(g):.2f}% p90 {100*np.quantile(g,0.9):.2f}% >1%: {(g>0.01).sum()}  succ {succ}  median CPU {np.median(t):.2f}")
if __name__!="__main__": args=[]
else: args=sys.argv[1:]
i=0
while i<len(args):
    name=args[i]; n=int(args[i+1]); files=args[i+2:i+2+n]; i+=2+n
    report(name, files)
