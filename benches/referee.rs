//! The referee on panda7's 20 golden states with every quantity asked (τ, g, M, C·q̇,
//! FD, the poses and Jacobians of 10 links) of an independent engine
//! (tests/support/independent.rs): when it conforms; when it reads a link's mass in
//! grams (the boundary search over all 5040 joint orders, then the diagnosis); when it
//! reads its joints in the reverse order (found at the boundary).

use criterion::{Criterion, criterion_group, criterion_main};
use semdyn::testing::{Finding, Referee, corpus};

#[path = "../tests/support/independent.rs"]
mod independent;
use independent::{Independent, Mistake};

fn bench(c: &mut Criterion) {
    let case = corpus::case("panda7").expect("case");
    let referee = Referee::case("panda7").expect("referee");
    let mut group = c.benchmark_group("referee_panda7");
    let _ = group.sample_size(10);
    for (name, mistake) in [
        ("conforms", Mistake::None),
        ("mass_in_grams", Mistake::Grams("panda_link4")),
        ("joint_order", Mistake::ReversedOrder),
    ] {
        let mut engine = Independent::new("independent", case.model_text, mistake.clone());
        let r = referee.check(&mut engine).expect("refereed");
        assert!(
            (mistake == Mistake::None) == (r.finding == Finding::Agrees),
            "{r}"
        );
        let _ = group.bench_function(name, |b| {
            b.iter(|| referee.check(&mut engine).expect("refereed"))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
