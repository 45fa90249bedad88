use sail_core::shapes;
fn main() {
    let q = shapes::quadrant(100.0, 0.04).unwrap();
    println!("J1* {:?}", q.j1);
    println!("J2* {}", q.j2);
    for k in 0..3 { println!("J3*_ij{} {}", k+1, q.j3.slice_last(k)); }
    println!("K2* {}", q.k2);
    for k in 0..3 { println!("K3*_ij{} {}", k+1, q.k3.slice_last(k)); }
    println!("L* {}", q.l);
    let t = shapes::four_quadrant(100.0, 0.04).unwrap();
    println!("J1 {:?}", t.j1);
    println!("J2 {}", t.j2);
    for k in 0..3 { println!("J3_ij{} {}", k+1, t.j3.slice_last(k)); }
    println!("K2 {}", t.k2);
    for k in 0..3 { println!("K3_ij{} {}", k+1, t.k3.slice_last(k)); }
    println!("L {}", t.l);
    let c = t.centres_of_pressure().unwrap();
    println!("{c:#?}");
}
