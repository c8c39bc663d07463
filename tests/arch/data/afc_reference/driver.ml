(* Runs zlscheck's AFC node (Euler at tstep) under a piecewise-constant pedal
   and a constant engine speed; prints t, A/F, A/F ref, mu, mode every 0.01 s over 55 s.
   Usage: driver TSTEP ENGINE_RPM SEGMENT_S V1 V2 ... *)
let () =
  let a = Sys.argv in
  let h = float_of_string a.(1) and rpm = float_of_string a.(2) and seg = float_of_string a.(3) in
  let vals = Array.init (Array.length a - 4) (fun i -> float_of_string a.(i + 4)) in
  let per = int_of_float (Float.round (0.01 /. h)) in
  let total = 5500 * per in
  let (Ztypes.Node { alloc; step; reset }) = Afc_d.afc h in
  let s = alloc () in
  reset s;
  for n = 0 to total do
    let t = float_of_int n *. h in
    (* the pedal held over each 0.01 s sample, as the plugin's host holds it *)
    let k = n / per in
    let tk = float_of_int k *. 0.01 in
    let i = min (Array.length vals - 1) (int_of_float (Float.floor ((tk +. 1e-9) /. seg))) in
    let af, afref, mu, mode = step s (vals.(i), rpm) in
    if n mod per = 0 then Printf.printf "%.2f %.12g %.12g %.12g %g\n" t af afref mu mode
  done
