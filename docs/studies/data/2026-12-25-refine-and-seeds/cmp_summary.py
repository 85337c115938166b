import h5py, numpy as np, sys
a=h5py.File(sys.argv[1],'r'); b=h5py.File(sys.argv[2],'r')
sa=a['summary'][:]; sb=b['summary'][:]
ia={r['case_index']:k for k,r in enumerate(sa)}
ta=a['timing'][:]; tb=b['timing'][:]
wa_by={r['case_index']:r['wall_time_s'] for r in ta}; wb_by={r['case_index']:r['wall_time_s'] for r in tb}
rows=[(sa[ia[r['case_index']]], r) for r in sb]
solved_a=sum(x['success'] for x,_ in rows); solved_b=sum(y['success'] for _,y in rows)
ea=sum(int(x['evaluations']) for x,_ in rows); eb=sum(int(y['evaluations']) for _,y in rows)
wa=sum(wa_by[y['case_index']] for _,y in rows); wb=sum(wb_by[y['case_index']] for _,y in rows)
print(f"cases {len(rows)}: solved {solved_a} -> {solved_b}; search evaluations {ea} -> {eb} ({eb/ea:.3f}x); wall-s {wa:.1f} -> {wb:.1f} ({wb/wa:.2f}x)")
both=[(x,y) for x,y in rows if x['success'] and y['success'] and x['label_source']!=b'full-brake']
g=np.array([(x['objective']-y['objective'])/y['objective'] for x,y in both])
print(f"swerves solved by both: {len(both)}; first above second: median {np.median(g)*100:.2f}%, p90 {np.percentile(g,90)*100:.2f}%, sum of objectives {sum(x['objective'] for x,_ in both):.4f} -> {sum(y['objective'] for _,y in both):.4f}")
for x,y in rows:
    if x['success']!=y['success']: print('changed:', y['case_index'], x['outcome'], y['outcome'])
