//! Any bytes as a modelDescription.xml: reading, the standard's rules and writing back must
//! return (an error or a description), never panic, overflow the stack or hang.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(md) = hydroarm_fmi2_schema::from_xml(text) {
        let _ = hydroarm_fmi2_schema::check(&md);
        if let Ok(xml) = hydroarm_fmi2_schema::to_xml(&md) {
            let _ = hydroarm_fmi2_schema::from_xml(&xml);
        }
        let _ = hydroarm_fmi2_schema::interface_guid(&md);
    }
});
