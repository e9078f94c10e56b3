# The conformance values of ../shared/specs/uav.md sections 1.4 and 1.6, from uavlib.py.
import time, math
from uavlib import *
r = SplitMix64(0); print([hex(r.next()) for _ in range(3)])
r = SplitMix64(42); print([repr(r.uniform()) for _ in range(3)])
t0=time.time()
d = load_world()
print("load/gen time", time.time()-t0)
ph, pl = d["phys"], d["plan"]
print("buildings", d["buildings"], "first", d["first"])
nz = sum(1 for v in ph if v != 0.0); print("phys nonzero", nz, "sum %.6f" % math.fsum(ph), "sum(seq) %.6f"%sum(ph), "max", repr(max(ph)))
nz2 = sum(1 for v in pl if v != 0.0); print("plan nonzero", nz2, "sum %.6f" % math.fsum(pl))
print("clear pts plan", [pl[(int(math.ceil(x))-1)*1000+int(math.ceil(y))-1] for x,y in CLEAR_POINTS])
# dilation unit test
H=[[0.0]*100 for _ in range(100)]; H[49][49]=30.0; H[1][1]=7.0
D=dilate(H,5)
ok = all((D[i][j]==30.0)==(44<=i<=54 and 44<=j<=54) for i in range(20,80) for j in range(20,80))
ok2 = all((D[i][j]==7.0)==(i<=6 and j<=6) for i in range(15) for j in range(15))
print("dilation unit", ok, ok2)
