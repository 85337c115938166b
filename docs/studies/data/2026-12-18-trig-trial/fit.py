import mpmath, numpy as np
mpmath.mp.dps = 50
def lsq(f, lo, hi, deg, n=200):
    nodes = [ (lo+hi)/2 + (hi-lo)/2*mpmath.cos(mpmath.pi*(k+mpmath.mpf(0.5))/n) for k in range(n)]
    A = mpmath.matrix(n, deg+1); b = mpmath.matrix(n,1)
    for i,z in enumerate(nodes):
        w = 1/f(z)  # relative error weighting
        for j in range(deg+1): A[i,j] = z**j * w
        b[i] = 1
    # normal equations via QR
    Q, R = mpmath.qr(A)
    x = mpmath.lu_solve(R[:deg+1,:deg+1], (Q.T*b)[:deg+1,0])
    return [x[j] for j in range(deg+1)]
def evalp(c, z):  # Horner in double
    r = 0.0
    for a in reversed(c): r = r*z + a
    return r
t8 = mpmath.tan(mpmath.pi/8)
fat = lambda z: mpmath.atan(mpmath.sqrt(z))/mpmath.sqrt(z) if z>0 else mpmath.mpf(1)
for deg in (8,9,10,11):
    c = lsq(fat, mpmath.mpf(0), t8*t8, deg)
    cd = [float(a) for a in c]
    err = 0
    for t in np.linspace(1e-6, float(t8), 4001):
        v = t*evalp(cd, t*t); ex = mpmath.atan(mpmath.mpf(t))
        err = max(err, float(abs((v-ex)/ex)))
    print("atan", deg, err, cd if deg==10 else "")
# sin(x)/x in z = x^2 on [0, (pi/2)^2]
fs = lambda z: mpmath.sin(mpmath.sqrt(z))/mpmath.sqrt(z) if z>0 else mpmath.mpf(1)
for deg in (7,8,9,10):
    c = lsq(fs, mpmath.mpf(0), (mpmath.pi/2)**2, deg)
    cd = [float(a) for a in c]
    err = 0
    for t in np.linspace(1e-6, float(mpmath.pi/2), 4001):
        v = t*evalp(cd, t*t); ex = mpmath.sin(mpmath.mpf(t))
        err = max(err, float(abs((v-ex)/ex)))
    print("sin", deg, err, cd if deg==9 else "")
