use exactwave::engine::{SolveError, SolveOptions};
use exactwave::number::BigRational;
use exactwave::render::{Report, render_json, render_text};
use exactwave::scene::Scene;
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let scene = Scene::from_toml_str(&text, "p").unwrap();
    let until = scene.until.clone().unwrap();
    let options = SolveOptions::until(until).with_max_events(40);
    let t0 = std::time::Instant::now();
    let r = scene.solve::<BigRational>(&options);
    eprintln!("solve {:?}", t0.elapsed());
    let sol = match r {
        Ok(s) => s,
        Err(SolveError::EventBudget { partial, .. }) => *partial,
    };
    let t0 = std::time::Instant::now();
    let report = Report::new(&sol, &[]);
    eprintln!("report {:?}", t0.elapsed());
    let t0 = std::time::Instant::now();
    render_json(&report);
    render_text(&report);
    eprintln!("render {:?}", t0.elapsed());
}
