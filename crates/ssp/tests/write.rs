//! write_ssp against small hand-written FMU archives (a modelDescription.xml in a zip: the
//! writer only reads the description), checked by reading the archive back with the zip
//! crate and parsing SystemStructure.ssd with quick-xml.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use hydroarm_ssp::{connections_by_name, fmpy_boolean_caveats, parameter_values, ssv_path, write_ssp, Component, Connection, ParameterValue, System, SSD_NAME};

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("hydroarm-ssp-test-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn var(name: &str, vr: u32, causality: &str, ty: &str) -> String {
    let (var, start) = match (causality, ty) {
        ("parameter", "Enumeration") => ("fixed", " start=\"2\""),
        ("parameter", "Real") => ("fixed", " start=\"1.0\""),
        ("parameter", "Integer") => ("fixed", " start=\"1\""),
        ("parameter", "Boolean") => ("fixed", " start=\"false\""),
        ("input", "Real") => ("continuous", " start=\"0.0\""),
        (_, _) => ("continuous", ""),
    };
    let attrs = if ty == "Enumeration" { format!(" declaredType=\"Mode\"{start}") } else { start.to_string() };
    format!("<ScalarVariable name=\"{name}\" valueReference=\"{vr}\" causality=\"{causality}\" variability=\"{var}\"><{ty}{attrs}/></ScalarVariable>")
}

fn fmu(path: &Path, id: &str, fmi_version: &str, vars: &[(&str, &str, &str)]) {
    let body: String = vars.iter().enumerate().map(|(i, (n, c, t))| var(n, i as u32, c, t)).collect();
    let outputs: String = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.1 == "output")
        .map(|(i, _)| format!("<Unknown index=\"{}\" dependencies=\"\"/>", i + 1))
        .collect();
    let xml = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"{fmi_version}\" modelName=\"{id}\" guid=\"{{00000000-0000-0000-0000-00000000000{}}}\">\
         <CoSimulation modelIdentifier=\"{id}\"/>\
         <TypeDefinitions><SimpleType name=\"Mode\"><Enumeration><Item name=\"a\" value=\"1\"/><Item name=\"b\" value=\"2\"/></Enumeration></SimpleType></TypeDefinitions>\
         <ModelVariables>{body}</ModelVariables><ModelStructure><Outputs>{outputs}</Outputs></ModelStructure></fmiModelDescription>",
        id.len() % 10
    );
    let mut z = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    z.start_file("modelDescription.xml", zip::write::SimpleFileOptions::default()).unwrap();
    z.write_all(xml.as_bytes()).unwrap();
    z.start_file(format!("binaries/linux64/{id}.so"), zip::write::SimpleFileOptions::default()).unwrap();
    z.write_all(b"not a real library").unwrap();
    z.finish().unwrap();
}

struct Fixture {
    plant: PathBuf,
    ctrl: PathBuf,
}

fn fixture(tag: &str) -> Fixture {
    let d = dir().join(tag);
    std::fs::create_dir_all(&d).unwrap();
    let plant = d.join("Plant.fmu");
    let ctrl = d.join("Ctrl.fmu");
    fmu(&plant, "Plant", "2.0", &[
        ("q[1]", "output", "Real"),
        ("contact", "output", "Boolean"),
        ("tau[1]", "input", "Real"),
        ("k", "parameter", "Real"),
        ("base.mode", "parameter", "Enumeration"),
    ]);
    fmu(&ctrl, "Ctrl", "2.0", &[
        ("q[1]", "input", "Real"),
        ("contact", "input", "Real"),
        ("tau[1]", "output", "Real"),
        ("mode", "parameter", "Enumeration"),
        ("count", "parameter", "Integer"),
        ("on", "parameter", "Boolean"),
    ]);
    Fixture { plant, ctrl }
}

fn conn(a: &str, av: &str, b: &str, bv: &str) -> Connection {
    Connection { from_component: a.into(), from_variable: av.into(), to_component: b.into(), to_variable: bv.into() }
}

fn system(f: &Fixture) -> System {
    System {
        name: "demo & <test>".into(),
        components: vec![
            Component {
                name: "plant".into(),
                fmu: f.plant.clone(),
                parameters: vec![("k".into(), ParameterValue::Real(0.1 + 0.2)), ("base.mode".into(), ParameterValue::Integer(3))],
            },
            Component {
                name: "controller".into(),
                fmu: f.ctrl.clone(),
                parameters: vec![
                    ("mode".into(), ParameterValue::Integer(1)),
                    ("count".into(), ParameterValue::Integer(-7)),
                    ("on".into(), ParameterValue::Boolean(true)),
                ],
            },
        ],
        connections: vec![conn("plant", "q[1]", "controller", "q[1]"), conn("controller", "tau[1]", "plant", "tau[1]")],
        start: 0.0,
        stop: 5.0,
        step: 1e-3,
    }
}

fn entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut e = z.by_index(i).unwrap();
            let mut b = Vec::new();
            e.read_to_end(&mut b).unwrap();
            (e.name().to_string(), b)
        })
        .collect()
}

/// (element name with prefix, attributes) of every start/empty element, in document order.
#[allow(deprecated)] // unescape_value: the standard XML 1.0 unescaping is what a reader does
fn elements(xml: &str) -> Vec<(String, Vec<(String, String)>)> {
    let mut r = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match r.read_event().unwrap() {
            quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e) => {
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.unwrap();
                        (a.key.into_inner().to_string(), a.unescape_value().unwrap().into_owned())
                    })
                    .collect();
                out.push((e.name().into_inner().to_string(), attrs));
            }
            quick_xml::events::Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn attr<'a>(e: &'a (String, Vec<(String, String)>), k: &str) -> &'a str {
    e.1.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str()).unwrap_or_else(|| panic!("{} has no {k}", e.0))
}

#[test]
fn archive_layout_and_system_structure() {
    let f = fixture("layout");
    let out = dir().join("layout.ssp");
    write_ssp(&system(&f), &out).unwrap();
    let e = entries(&out);
    let names: Vec<&str> = e.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, [SSD_NAME, "resources/", "resources/demo____test_.ssv", "resources/Plant.fmu", "resources/Ctrl.fmu"]);
    assert_eq!(e[3].1, std::fs::read(&f.plant).unwrap(), "FMU copied byte for byte");
    assert_eq!(String::from_utf8(e[2].1.clone()).unwrap(), parameter_values(&system(&f)).unwrap());
    let xml = String::from_utf8(e[0].1.clone()).unwrap();
    let els = elements(&xml);
    let root = &els[0];
    assert_eq!(root.0, "ssd:SystemStructureDescription");
    assert_eq!(attr(root, "xmlns:ssd"), "http://ssp-standard.org/SSP1/SystemStructureDescription");
    assert_eq!(attr(root, "xmlns:ssv"), "http://ssp-standard.org/SSP1/SystemStructureParameterValues");
    assert_eq!(attr(root, "version"), "1.0");
    assert_eq!(attr(root, "name"), "demo & <test>", "escaped and read back");
    let comps: Vec<_> = els.iter().filter(|e| e.0 == "ssd:Component").collect();
    assert_eq!(comps.iter().map(|c| attr(c, "source")).collect::<Vec<_>>(), ["resources/Plant.fmu", "resources/Ctrl.fmu"]);
    // connectors of the plant: q[1] output Real, tau[1] input Real (in that order), each followed by its type
    let idx: Vec<usize> = els.iter().enumerate().filter(|(_, e)| e.0 == "ssd:Connector").map(|(i, _)| i).collect();
    let con: Vec<(&str, &str, &str)> = idx.iter().map(|&i| (attr(&els[i], "name"), attr(&els[i], "kind"), els[i + 1].0.as_str())).collect();
    assert_eq!(con, [
        ("q[1]", "output", "ssc:Real"),
        ("tau[1]", "input", "ssc:Real"),
        ("q[1]", "input", "ssc:Real"),
        ("tau[1]", "output", "ssc:Real"),
    ]);
    let params: Vec<(&str, &str, &str)> = els
        .iter()
        .enumerate()
        .filter(|(_, e)| e.0 == "ssv:Parameter")
        .map(|(i, e)| (attr(e, "name"), els[i + 1].0.as_str(), attr(&els[i + 1], "value")))
        .collect();
    assert_eq!(params, [
        ("k", "ssv:Real", "0.30000000000000004"),
        ("base.mode", "ssv:Integer", "3"),
        ("mode", "ssv:Integer", "1"),
        ("count", "ssv:Integer", "-7"),
        ("on", "ssv:Boolean", "true"),
    ]);
    assert_eq!(attr(&params_set(&els)[0], "name"), "plant");
    let c: Vec<_> = els.iter().filter(|e| e.0 == "ssd:Connection").collect();
    assert_eq!(c.len(), 2);
    assert_eq!(
        (attr(c[1], "startElement"), attr(c[1], "startConnector"), attr(c[1], "endElement"), attr(c[1], "endConnector")),
        ("controller", "tau[1]", "plant", "tau[1]")
    );
    let de = els.iter().find(|e| e.0 == "ssd:DefaultExperiment").unwrap();
    assert_eq!((attr(de, "startTime"), attr(de, "stopTime")), ("0.0", "5.0"));
    let fixed = els.iter().find(|e| e.0 == "osp:FixedStepAlgorithm").unwrap();
    assert_eq!(attr(fixed, "baseStepSize"), "0.001");
    let ann = els.iter().find(|e| e.0 == "ssc:Annotation").unwrap();
    assert_eq!(attr(ann, "type"), "com.opensimulationplatform");
}

/// The `.ssv` copy: one parameter set named after the system, every value of every
/// component as `<component>.<variable>` with the same type and text as inline; a Boolean
/// equal to the FMU's start value left out (fmpy would set it true).
#[test]
fn parameter_values_file() {
    let f = fixture("ssv");
    let mut sys = system(&f);
    assert_eq!(ssv_path(&sys), "resources/demo____test_.ssv");
    let xml = parameter_values(&sys).unwrap();
    println!("{xml}");
    let els = elements(&xml);
    assert_eq!(els[0].0, "ssv:ParameterSet");
    assert_eq!(attr(&els[0], "xmlns:ssv"), "http://ssp-standard.org/SSP1/SystemStructureParameterValues");
    assert_eq!((attr(&els[0], "version"), attr(&els[0], "name")), ("1.0", "demo & <test>"));
    let params = |els: &[(String, Vec<(String, String)>)]| -> Vec<(String, String, String)> {
        els.iter()
            .enumerate()
            .filter(|(_, e)| e.0 == "ssv:Parameter")
            .map(|(i, e)| (attr(e, "name").to_string(), els[i + 1].0.clone(), attr(&els[i + 1], "value").to_string()))
            .collect()
    };
    let got = params(&els);
    let want = [
        ("plant.k", "ssv:Real", "0.30000000000000004"),
        ("plant.base.mode", "ssv:Integer", "3"),
        ("controller.mode", "ssv:Integer", "1"),
        ("controller.count", "ssv:Integer", "-7"),
        ("controller.on", "ssv:Boolean", "true"),
    ];
    assert_eq!(got, want.map(|(a, b, c)| (a.to_string(), b.to_string(), c.to_string())));
    assert!(fmpy_boolean_caveats(&sys).unwrap().is_empty());
    // `on` = false is the FMU's start value: left out of the .ssv (still inline in the SSD).
    sys.components[1].parameters[2].1 = ParameterValue::Boolean(false);
    let got = params(&elements(&parameter_values(&sys).unwrap()));
    assert_eq!(got.len(), 4);
    assert!(got.iter().all(|p| p.0 != "controller.on"), "{got:?}");
    assert!(system_structure_has(&sys, "<ssv:Parameter name=\"on\"><ssv:Boolean value=\"false\"/>"));
    assert!(fmpy_boolean_caveats(&sys).unwrap().is_empty());
}

fn system_structure_has(sys: &System, text: &str) -> bool {
    hydroarm_ssp::system_structure(sys).unwrap().contains(text)
}

fn params_set(els: &[(String, Vec<(String, String)>)]) -> Vec<(String, Vec<(String, String)>)> {
    els.iter().filter(|e| e.0 == "ssv:ParameterSet").cloned().collect()
}

#[test]
fn same_system_same_bytes() {
    let f = fixture("det");
    let (a, b) = (dir().join("det-a.ssp"), dir().join("det-b.ssp"));
    write_ssp(&system(&f), &a).unwrap();
    write_ssp(&system(&f), &b).unwrap();
    assert_eq!(std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
}

#[test]
fn coupling_by_name_finds_matching_outputs_and_inputs() {
    let f = fixture("byname");
    let c = connections_by_name(("plant", &f.plant), ("controller", &f.ctrl)).unwrap();
    // contact is Boolean in the plant and Real in the controller: not connected
    assert_eq!(c, [conn("plant", "q[1]", "controller", "q[1]")]);
    let c = connections_by_name(("controller", &f.ctrl), ("plant", &f.plant)).unwrap();
    assert_eq!(c, [conn("controller", "tau[1]", "plant", "tau[1]")]);
}

fn fails(tag: &str, change: impl FnOnce(&mut System, &Fixture), expect: &[&str]) {
    let f = fixture(tag);
    let mut s = system(&f);
    change(&mut s, &f);
    let out = dir().join(format!("{tag}.ssp"));
    let e = write_ssp(&s, &out).unwrap_err();
    println!("{tag}: {e}");
    for x in expect {
        assert!(e.contains(x), "{tag}: error {e:?} does not mention {x:?}");
    }
    assert!(!out.exists(), "{tag}: a failed write left {}", out.display());
}

#[test]
fn every_bad_system_is_a_named_error() {
    fails("unknown-var", |s, _| s.connections[0].from_variable = "q[9]".into(), &["no variable q[9]", "plant"]);
    fails("unknown-comp", |s, _| s.connections[0].to_component = "ghost".into(), &["no component ghost"]);
    fails("causality", |s, _| s.connections[0] = conn("plant", "tau[1]", "controller", "q[1]"), &["plant.tau[1]", "Input", "expected Output"]);
    fails("type", |s, _| s.connections[0] = conn("plant", "contact", "controller", "contact"), &["types differ", "Boolean -> Real"]);
    fails("twice", |s, _| s.connections.push(conn("plant", "q[1]", "controller", "q[1]")), &["controller.q[1]", "more than one"]);
    fails("param-unknown", |s, _| s.components[1].parameters.push(("gain".into(), ParameterValue::Real(1.0))), &["no variable gain"]);
    fails("param-type", |s, _| s.components[1].parameters[0].1 = ParameterValue::Real(1.0), &["mode is Integer", "Real"]);
    fails("param-output", |s, _| s.components[1].parameters.push(("tau[1]".into(), ParameterValue::Real(1.0))), &["tau[1] is not a parameter"]);
    fails("param-nan", |s, _| s.components[0].parameters[0].1 = ParameterValue::Real(f64::NAN), &["k = NaN", "not finite"]);
    fails("missing-fmu", |s, f| s.components[0].fmu = f.plant.with_file_name("Nope.fmu"), &["Nope.fmu"]);
    fails("not-zip", |s, f| {
        std::fs::write(&f.plant, b"garbage").unwrap();
        s.components[0].fmu = f.plant.clone();
    }, &["Plant.fmu", "not a zip"]);
    fails("fmi1", |s, f| {
        fmu(&f.plant, "Plant", "1.0", &[("q[1]", "output", "Real")]);
        s.components[0].fmu = f.plant.clone();
    }, &["Plant.fmu", "fmiVersion \"1.0\""]);
    fails("step", |s, _| s.step = 0.0, &["communication step 0"]);
    fails("stop", |s, _| s.stop = -1.0, &["stop time -1"]);
    fails("dup-comp", |s, _| s.components[1].name = "plant".into(), &["component plant appears twice"]);
    fails("same-file-name", |s, f| {
        let other = f.ctrl.parent().unwrap().join("sub");
        std::fs::create_dir_all(&other).unwrap();
        std::fs::copy(&f.ctrl, other.join("Plant.fmu")).unwrap();
        s.components[1].fmu = other.join("Plant.fmu");
    }, &["same file name Plant.fmu"]);
}
