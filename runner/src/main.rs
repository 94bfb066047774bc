fn main() {
    for k in polycmc::kinds::registry() {
        println!("{} — {}", k.name(), k.doc());
    }
}
