// The runtime name "world" is semdyn's World: no other marker takes it, of any kind.
semdyn::tags! {
    point Origin = "world";
}
fn main() {}
