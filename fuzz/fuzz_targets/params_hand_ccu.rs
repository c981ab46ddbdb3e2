#![no_main]
stamas_fuzz::target!(params, hand_ccu::HandCcu);
