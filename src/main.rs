fn main() {
    println!("exactwave: CLI under construction");
}
