(* Plain-float stand-in for zlscheck's MyOp (which carries derivatives). *)
type t = float
let make x = x
let get x = x
let ( + ) = ( +. ) let ( - ) = ( -. ) let ( * ) = ( *. ) let ( / ) = ( /. )
let ( ~- ) = ( ~-. )
let ( ** ) = ( ** )
let min (a : float) b = Stdlib.min a b
let max (a : float) b = Stdlib.max a b
let sqrt = Stdlib.sqrt
let infinity = Stdlib.infinity
let translate x c = x +. c
let scale x c = x *. c
let to_string = string_of_float
let ( < ) (a : float) b = Stdlib.( < ) a b
let ( <= ) (a : float) b = Stdlib.( <= ) a b
let ( > ) (a : float) b = Stdlib.( > ) a b
let ( >= ) (a : float) b = Stdlib.( >= ) a b
let ( = ) (a : float) b = Stdlib.( = ) a b
let copysign a b = if a *. b >= 0. then a else -. a
let abs a = Stdlib.abs_float a
let pow t f = t ** f
let mod_t t1 t2 = t1 -. (Stdlib.floor (t1 /. t2)) *. t2
