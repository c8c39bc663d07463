# Four corrections to zlscheck's generated AFC model, each read from the
# competition's AbstractFuelControl_M1.slx (blockdiagram.xml):
import re, sys
src = open('afc_d.ml').read()
def sub(old, new, count=1):
    global src
    n = src.count(old)
    assert n == count, (old, n)
    src = src.replace(old, new)
# 1. tau_ww is looked up by engine speed in rpm (the subsystem's local Goto 'Omega' carries rad/s to rpm).
sub("Afc_utils.lookup_tau_ww (omega_878 , cyl_air_charge_876)",
    "Afc_utils.lookup_tau_ww ((MyOp.scale omega_878  Afc_utils.rad2rpm) , cyl_air_charge_876)")
# 2. The PI's integrator (Sum2 -> UnitDelay1) includes the current error at its first execution too.
sub("""          if self.i_939
          then MyOp.make 0.
          else""", """          if self.i_939
          then MyOp.scale (MyOp.(-) abf_meas_932  abf_ref_933) (( *. ) 0.01  0.14)
          else""")
# 3. The PI is an enabled subsystem (enabled when the mode is 0): it runs, and integrates, only in closed loop.
for x in ("1305", "1153", "1008"):
    pass
pat = re.compile(r"let \(x_(\d+):MyOp\.t\) =\s*MyOp\.translate \((i_\d+_step self\.i_\d+\s*\(self\.abf_ref_\d+ ,\s*abf_meas_\d+\))\)\s*1\. in\s*let \(fb_fuel_(\d+):MyOp\.t\) =\s*if \(>\) (self\.mode_\d+)  \(MyOp\.make 0\.5\)\s*then MyOp\.make 1\.\s*else x_\d+ in")
src, n = pat.subn(lambda m: f"let (fb_fuel_{m.group(3)}:MyOp.t) = if (>) {m.group(4)} (MyOp.make 0.5) then MyOp.make 1. else MyOp.translate ({m.group(2)}) 1. in", src)
assert n >= 1, n

open('afc_d.ml', 'w').write(src)
u = open('afc_utils.ml').read()
assert u.count("let pi = 3.1416") == 1
# 4. Simulink's pi, not 3.1416.
open('afc_utils.ml', 'w').write(u.replace("let pi = 3.1416", "let pi = 4. *. atan 1."))
# 5. The transport delay's buffer holds 20480 samples, 1 s at Euler steps of 5e-5 s but
#    0.2 s at 1e-5 s, shorter than the delay (0.2-0.8 s): made long enough for 60 s at 1e-5 s.
u = open('afc_utils.ml').read()
assert u.count("20480") == 1
open('afc_utils.ml', 'w').write(u.replace("20480", "6000000"))
# 6. The 2-D lookup (kappa, tau_ww, the transport delay's table): the generated
#    interp2 takes the segment below the input's between breakpoints (and at
#    the upper charge edge the first columns); replaced by Simulink's linear
#    interpolation with linear extrapolation, appended so that it shadows it.
i = open('afc_interp.ml').read()
i += """
(* Bilinear on the segment holding the input, extrapolating from the end segments. *)
let interp2 (line, col, vals) =
  fun (l, c) ->
  let seg axis x =
    let n = Array.length axis in
    let i = ref 0 in
    while !i + 2 < n && MyOp.get x >= MyOp.get axis.(!i + 1) do incr i done;
    !i in
  let i = seg line l and j = seg col c in
  let lin x0 x1 y0 y1 x = MyOp.(y0 + (x - x0) / (x1 - x0) * (y1 - y0)) in
  let at k = lin line.(i) line.(i + 1) vals.(i).(k) vals.(i + 1).(k) l in
  lin col.(j) col.(j + 1) (at j) (at (j + 1)) c
"""
open('afc_interp.ml', 'w').write(i)
# 7. Normal mode starts when the sample counter's sum (previous + 0.01 s,
#    Sum -> Relational Operator in normal_mode_detection) reaches 10 s; the
#    generated code compares the previous value, one 0.01 s sample late.
src = open('afc_d.ml').read()
src, n = re.subn(r"\(>=\) (x_\d+)(\s+)(normal_mode_start_time_\d+)", r"(>=) (MyOp.(+) \1 (MyOp.make 0.01))\2\3", src)
assert n == 4, n
open('afc_d.ml', 'w').write(src)
