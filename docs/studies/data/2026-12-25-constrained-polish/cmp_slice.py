import h5py, numpy as np, sys
a=h5py.File(sys.argv[1],'r'); b=h5py.File(sys.argv[2],'r')
tb=b['timing'][:]; ta=a['timing'][:]
idx=tb['case_index']; wa=ta['wall_time_s'][idx]; wb=tb['wall_time_s']
def attrs(f, i, names):
    g=f['cases/%06d'%i]; return [g.attrs[n] for n in names]
rows=[]
for j,i in enumerate(idx):
    oa,sa,la=attrs(a,i,['objective','outcome','label_source']); ob,sb,lb=attrs(b,i,['objective','outcome','label_source'])
    d=lambda x: x.decode() if isinstance(x,bytes) else x
    rows.append((i,d(sa),oa,d(la),d(sb),ob,d(lb),wa[j],wb[j]))
sa=sum(r[1]=='success' for r in rows); sb=sum(r[4]=='success' for r in rows)
print(f"cases {len(rows)}: solved {sa} -> {sb}; wall-s {wa.sum():.1f} -> {wb.sum():.1f} ({wb.sum()/wa.sum():.2f}x)")
both=[r for r in rows if r[1]=='success' and r[4]=='success' and r[3]!='full-brake']
g=np.array([(r[2]-r[5])/r[5] for r in both])
print(f"swerves solved by both: {len(both)}; default above the variant: median {np.median(g)*100:.2f}%, p90 {np.percentile(g,90)*100:.2f}%, sum of objectives {sum(r[2] for r in both):.4f} -> {sum(r[5] for r in both):.4f}")
for r in rows:
    if (r[1]=='success')!=(r[4]=='success'): print('changed:',r)
def evals(f, i):
    return int(f['cases/%06d/history' % i]['evaluations'][-1])
ea=sum(evals(a,i) for i in idx); eb=sum(evals(b,i) for i in idx)
sb_idx=[r[0] for r in rows if r[4]=='success']; fb_idx=[r[0] for r in rows if r[4]!='success']
print(f"search evaluations {ea} -> {eb} ({eb/ea:.2f}x); in the variant's successes {sum(evals(a,i) for i in sb_idx)} -> {sum(evals(b,i) for i in sb_idx)}, failures {sum(evals(a,i) for i in fb_idx)} -> {sum(evals(b,i) for i in fb_idx)}")
t_s=[r for r in rows if r[4]=='success']; t_f=[r for r in rows if r[4]!='success']
print(f"time in the variant's successes {sum(r[8] for r in t_s):.1f} (default {sum(r[7] for r in t_s):.1f}); failures {sum(r[8] for r in t_f):.1f} (default {sum(r[7] for r in t_f):.1f})")
