//! DemoOscillator FMU: the reference model of `fmi-export`, exported.

fmi_export::export_fmu!(fmi_export::demo::Oscillator);
