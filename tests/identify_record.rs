//! A record as `semdyn track --record` writes it, read back for identification: every
//! sample as the run had it, the motor torque from the currents in the arm's units;
//! malformed records refused naming the line and the column.

use std::sync::atomic::AtomicBool;

use semdyn::control::tracking::{Gains, Scheme, TrackerConfig};
use semdyn::identify::record::{Record, RecordError};
use semdyn::session::arm::{Arm, EmulatedArm, PlantOptions};
use semdyn::session::track::{Plan, run};
use semdyn::verify::{VerifyOptions, verify};
use semdyn::youbot::RawAngles;
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::units::JointDrive;

#[test]
fn a_tracking_runs_record_reads_back_sample_for_sample() {
    let model = verify(
        semdyn::youbot::reference::store_model().unwrap(),
        &VerifyOptions::default().states(10),
        |_| (),
    )
    .unwrap();
    let mut arm = EmulatedArm::at(RawAngles::candle(&CandleOffsets::quick_reference()));
    arm.realism = PlantOptions::realistic();
    let mut plan = Plan::new(
        model,
        TrackerConfig::new(Scheme::Alternate, Gains::thesis()),
        Arm::Emulated(arm),
    );
    plan.duration = 1.0;
    plan.approach_velocity = 1.5;
    let outcome = run(&plan, &AtomicBool::new(false), |_| ()).unwrap();
    assert!(outcome.passed(), "{:?}", outcome.faults);
    let record = Record::from_csv(&outcome.csv()).unwrap();
    assert_eq!(record.len(), outcome.samples.len());
    assert!((record.dt() - 1e-3).abs() < 1e-9);
    assert_eq!(record.rows_in("track").len(), 1000);
    for (k, s) in outcome.samples.iter().enumerate() {
        for j in 0..5 {
            // The CSV writes shortest round-trip floats: exact.
            assert_eq!(record.angles(j)[k], s.q[j]);
            assert_eq!(record.currents(j)[k], s.current[j]);
            assert_eq!(record.commanded(j)[k], s.torques.total[j]);
            assert_eq!(record.desired(j)[k], s.desired.q[j]);
        }
    }
    // Holding the arm takes current: the motor torque is the arm's kt·N times it.
    let tau = record.motor_torque(1);
    let k = record.len() / 2;
    assert_eq!(
        tau[k],
        JointDrive::ARM[1].amps_to_torque(record.currents(1)[k])
    );
    assert!(tau.iter().any(|t| t.abs() > 0.05));
}

fn header() -> String {
    let mut s = String::from("t,phase");
    for name in ["q_d", "qd_d", "q", "qd", "tau", "tau_model", "current"] {
        for j in 1..=5 {
            s.push_str(&format!(",{name}{j}"));
        }
    }
    s
}

fn row(t: f64) -> String {
    let mut s = format!("{t},track");
    for _ in 0..35 {
        s.push_str(",0.25");
    }
    s
}

#[test]
fn malformed_records_are_refused_naming_where() {
    assert_eq!(Record::from_csv(""), Err(RecordError::Empty));
    assert_eq!(
        Record::from_csv(&format!("{}\n{}\n", header(), row(0.0))),
        Err(RecordError::Empty)
    );
    let no_current = header().replace(",current3", ",curent3");
    assert_eq!(
        Record::from_csv(&format!("{no_current}\n{}\n{}\n", row(0.0), row(0.001))),
        Err(RecordError::MissingColumn("current3".into()))
    );
    let bad = row(0.001).replacen("0.25", "nan", 3);
    assert_eq!(
        Record::from_csv(&format!("{}\n{}\n{bad}\n", header(), row(0.0))),
        Err(RecordError::Number {
            line: 3,
            column: "q_d1".into(),
            text: "nan".into()
        })
    );
    let short = "0.001,track,1";
    assert!(matches!(
        Record::from_csv(&format!("{}\n{}\n{short}\n", header(), row(0.0))),
        Err(RecordError::Fields {
            line: 3,
            found: 3,
            ..
        })
    ));
    assert!(matches!(
        Record::from_csv(&format!(
            "{}\n{}\n{}\n{}\n",
            header(),
            row(0.0),
            row(0.001),
            row(0.0035)
        )),
        Err(RecordError::Time { line: 4, .. })
    ));
}
